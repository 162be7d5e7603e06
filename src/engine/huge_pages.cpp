#include "engine/huge_pages.hpp"

#include <cstdlib>
#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace analogies {
namespace {

constexpr size_t kHugePage = size_t{2} << 20;

// OpenCV's own allocator, except for where the bytes come from.
class HugePageAllocator : public cv::MatAllocator {
public:
    cv::UMatData* allocate(int dims, const int* sizes, int type, void* data0, size_t* step, cv::AccessFlag,
                           cv::UMatUsageFlags) const override {
        CV_Assert(!data0);  // only hugePageMat's create() comes here, never a user's buffer
        size_t total = CV_ELEM_SIZE(type);
        for (int i = dims - 1; i >= 0; --i) {
            if (step) step[i] = total;
            total *= sizes[i];
        }
        auto* u = new cv::UMatData(this);
        u->size = total;
        const size_t rounded = (total + kHugePage - 1) / kHugePage * kHugePage;
        void* data = std::aligned_alloc(kHugePage, rounded);
        if (!data) {
            delete u;
            CV_Error(cv::Error::StsNoMem, "out of memory for a huge-page buffer");
        }
#if defined(__linux__)
        madvise(data, rounded, MADV_HUGEPAGE);  // a hint: without huge pages the buffer still works
#endif
        u->data = u->origdata = static_cast<uchar*>(data);
        return u;
    }

    bool allocate(cv::UMatData* u, cv::AccessFlag, cv::UMatUsageFlags) const override { return u != nullptr; }

    void deallocate(cv::UMatData* u) const override {
        if (!u) return;
        CV_Assert(u->urefcount == 0 && u->refcount == 0);
        std::free(u->origdata);
        delete u;
    }
};

}  // namespace

cv::Mat hugePageMat(int rows, int cols, int type) {
    // Never destroyed, as OpenCV's own allocator is not: a Mat may be freed during static destruction.
    static HugePageAllocator* const allocator = new HugePageAllocator;
    cv::Mat m;
    if (static_cast<size_t>(rows) * cols * CV_ELEM_SIZE(type) >= kHugePage)
        m.allocator = allocator;
    m.create(rows, cols, type);
    return m;
}

}  // namespace analogies
