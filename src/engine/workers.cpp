#include "engine/workers.hpp"

#include <algorithm>

namespace analogies {
namespace {

thread_local Workers* in_use = nullptr;

}  // namespace

struct Workers::Job {
    Job(const std::function<void(int)>& b, int t, std::mutex& m) : body(b), tasks(t), mutex(m) {}
    const std::function<void(int)>& body;
    const int tasks;
    std::mutex& mutex;  // the Workers' own: guards the fields below
    int next = 0;       // the next task to claim
    int running = 1;    // threads holding the job, its caller's included
    std::exception_ptr error;
};

int workerCount(int threads) {
    return threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

Workers::Workers(int count) : count_(workerCount(count)) {
    for (int i = 1; i < count_; ++i) threads_.emplace_back([this] { loop(); });
}

Workers::~Workers() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stopping_ = true;
    }
    wake_.notify_all();
    for (std::thread& t : threads_) t.join();
}

void Workers::work(Job& job) {
    std::unique_lock<std::mutex> lock(job.mutex);
    while (job.next < job.tasks) {
        const int task = job.next++;
        lock.unlock();
        try {
            job.body(task);
        } catch (...) {
            lock.lock();
            if (!job.error) job.error = std::current_exception();
            job.next = job.tasks;  // no more tasks start
            continue;
        }
        lock.lock();
    }
}

void Workers::run(int tasks, const std::function<void(int)>& body) {
    if (tasks <= 0) return;
    if (count_ == 1 || tasks == 1) {
        for (int task = 0; task < tasks; ++task) body(task);
        return;
    }
    Job job(body, tasks, mutex_);
    {
        std::lock_guard<std::mutex> lock(mutex_);
        jobs_.push_back(&job);
    }
    wake_.notify_all();
    WorkersInUse use(*this);  // a loop started by a task runs here too
    work(job);
    std::unique_lock<std::mutex> lock(mutex_);
    jobs_.erase(std::find(jobs_.begin(), jobs_.end(), &job));
    --job.running;
    ended_.wait(lock, [&] { return job.running == 0; });
    if (job.error) std::rethrow_exception(job.error);
}

void Workers::loop() {
    in_use = this;
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
        Job* job = nullptr;
        wake_.wait(lock, [&] {
            // The newest job with a task left: a loop started from within a task comes first.
            for (auto it = jobs_.rbegin(); it != jobs_.rend() && !job; ++it)
                if ((*it)->next < (*it)->tasks) job = *it;
            return stopping_ || job;
        });
        if (stopping_) return;
        ++job->running;
        lock.unlock();
        work(*job);
        lock.lock();
        if (--job->running == 0) ended_.notify_all();
    }
}

WorkersInUse::WorkersInUse(Workers& workers) : outer_(in_use) { in_use = &workers; }

WorkersInUse::~WorkersInUse() { in_use = outer_; }

void parallelForRanges(int n, const std::function<void(int, int)>& body) {
    Workers& workers = currentWorkers();
    const int ranges = std::min(n, 4 * workers.count());  // a few each, so that a slow one is shared out
    workers.run(ranges, [&](int i) {
        body(static_cast<int>(static_cast<long>(n) * i / ranges),
             static_cast<int>(static_cast<long>(n) * (i + 1) / ranges));
    });
}

Workers& currentWorkers() {
    if (in_use) return *in_use;
    static Workers every_core(0);
    return every_core;
}

}  // namespace analogies
