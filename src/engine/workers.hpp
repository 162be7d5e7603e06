// The engine's worker threads. Whoever synthesises owns a Workers of the count it was given (a
// synthesizer makes one from AnalogyParams::threads), so the count is a value, not process-wide
// state: two synthesizers with different counts run side by side. The engine's loops call
// parallelFor, which runs on the Workers in use on the calling thread (WorkersInUse), and where
// none is, on one shared Workers of every core. A loop started from within a task runs on the same
// workers, which take up its tasks as they come free (OpenCV's parallel_for_ runs a nested loop
// serially).
#pragma once
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace analogies {

// The count of a Workers(threads): `threads`, or the machine's cores where it is 0.
int workerCount(int threads);

class Workers {
public:
    // count - 1 threads beside the caller's; 0: the machine's cores.
    explicit Workers(int count);
    ~Workers();
    Workers(const Workers&) = delete;
    Workers& operator=(const Workers&) = delete;

    int count() const { return count_; }
    // body(task) for every task in [0, tasks), on these workers and the calling thread; returns
    // once every task has ended, rethrowing the first exception a task threw.
    void run(int tasks, const std::function<void(int task)>& body);

private:
    struct Job;
    void loop();
    static void work(Job& job);  // claims and runs the job's tasks until none is left

    int count_;
    std::mutex mutex_;  // guards everything below
    std::condition_variable wake_, ended_;
    std::vector<Job*> jobs_;  // newest last; each waits in its caller's run()
    bool stopping_ = false;
    std::vector<std::thread> threads_;
};

// The Workers that parallelFor uses on this thread for the scope's life.
class WorkersInUse {
public:
    explicit WorkersInUse(Workers& workers);
    ~WorkersInUse();
    WorkersInUse(const WorkersInUse&) = delete;
    WorkersInUse& operator=(const WorkersInUse&) = delete;

private:
    Workers* outer_;
};

// The Workers in use on this thread.
Workers& currentWorkers();
// body(task) for every task in [0, tasks), on the Workers in use.
inline void parallelFor(int tasks, const std::function<void(int task)>& body) { currentWorkers().run(tasks, body); }
// body(begin, end) over [0, n), cut into a few ranges per worker, on the Workers in use.
void parallelForRanges(int n, const std::function<void(int begin, int end)>& body);

}  // namespace analogies
