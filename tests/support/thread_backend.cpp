#include "support/thread_backend.hpp"

#include <atomic>
#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/core/parallel/parallel_backend.hpp>
#include <thread>
#include <vector>

namespace analogies::test {
namespace {

thread_local int t_thread_index = 0;

class StdThreadBackend : public cv::parallel::ParallelForAPI {
public:
    explicit StdThreadBackend(int threads) : threads_(threads) {}

    void parallel_for(int tasks, FN_parallel_for_body_cb_t body, void* data) override {
        std::atomic<int> next{0};
        auto work = [&](int index) {
            t_thread_index = index;
            for (int task = next++; task < tasks; task = next++) body(task, task + 1, data);
        };
        std::vector<std::thread> workers;
        for (int i = 1; i < threads_; ++i) workers.emplace_back(work, i);
        work(0);
        for (std::thread& w : workers) w.join();
    }
    int getThreadNum() const override { return t_thread_index; }
    int getNumThreads() const override { return threads_; }
    int setNumThreads(int threads) override {
        const int before = threads_;
        threads_ = threads > 0 ? threads : 2;
        return before;
    }
    const char* getName() const override { return "std::thread (tests)"; }

private:
    int threads_;
};

}  // namespace

void useStdThreadBackend(int threads) {
    cv::parallel::setParallelForBackend(std::make_shared<StdThreadBackend>(threads));
}

}  // namespace analogies::test
