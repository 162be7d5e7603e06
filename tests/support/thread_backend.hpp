// OpenCV's parallel_for_ on plain std::threads, for ThreadSanitizer builds: Debian's OpenCV runs
// parallel_for_ on TBB, whose pool is not instrumented, so its hand-offs would read as races;
// std::thread's start and join are seen by TSan, so the engine's own sharing of memory between
// workers is what gets checked. Real threads, real concurrency: only the pool differs.
#pragma once

namespace analogies::test {

// Makes OpenCV's parallel_for_ run on `threads` std::threads from now on.
void useStdThreadBackend(int threads);

}  // namespace analogies::test
