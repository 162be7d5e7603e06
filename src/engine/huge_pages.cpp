#include "engine/huge_pages.hpp"

#include <sys/mman.h>

#include <cstdint>

namespace analogies {
namespace {

constexpr size_t kHugePage = size_t{2} << 20;

size_t roundedToHugePages(size_t bytes) { return (bytes + kHugePage - 1) / kHugePage * kHugePage; }

// Whole 2 MiB-aligned pages mapped for this buffer alone and unmapped when it is freed: from
// malloc's heap, a freed huge-page region would go on holding whole 2 MiB pages for the small
// allocations that reuse it.
void* mapHugePages(size_t bytes) {
    const size_t span = bytes + kHugePage;  // room to slide to a 2 MiB boundary
    void* mapped = mmap(nullptr, span, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (mapped == MAP_FAILED) return nullptr;
    auto* const start = static_cast<uchar*>(mapped);
    auto* const aligned = reinterpret_cast<uchar*>((reinterpret_cast<uintptr_t>(start) + kHugePage - 1) & ~(kHugePage - 1));
    if (aligned > start) munmap(start, aligned - start);
    if (aligned + bytes < start + span) munmap(aligned + bytes, start + span - (aligned + bytes));
#if defined(MADV_HUGEPAGE)
    madvise(aligned, bytes, MADV_HUGEPAGE);  // a hint: without huge pages the buffer still works
#endif
    return aligned;
}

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
        void* data = mapHugePages(roundedToHugePages(total));
        if (!data) CV_Error(cv::Error::StsNoMem, "out of memory for a huge-page buffer");
        auto* u = new cv::UMatData(this);
        u->size = total;
        u->data = u->origdata = static_cast<uchar*>(data);
        return u;
    }

    bool allocate(cv::UMatData* u, cv::AccessFlag, cv::UMatUsageFlags) const override { return u != nullptr; }

    void deallocate(cv::UMatData* u) const override {
        if (!u) return;
        CV_Assert(u->urefcount == 0 && u->refcount == 0);
        munmap(u->origdata, roundedToHugePages(u->size));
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
