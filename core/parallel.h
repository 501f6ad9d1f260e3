#pragma once
// parallelFor: splits [begin, end) into contiguous chunks over the machine's cores. Deterministic
// as long as `body` writes only to its own indices. Exceptions from any chunk are rethrown.

#include <algorithm>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace cornrow::core {

template <typename F> void parallelFor(int begin, int end, F&& body)
{
    const int count = end - begin;
    if (count <= 0)
        return;
    const int threads = std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, count);
    if (threads == 1) {
        for (int i = begin; i < end; ++i)
            body(i);
        return;
    }
    std::exception_ptr failure;
    std::mutex failureMutex;
    std::vector<std::thread> workers;
    workers.reserve(static_cast<std::size_t>(threads));
    for (int t = 0; t < threads; ++t) {
        const int lo = begin + count * t / threads;
        const int hi = begin + count * (t + 1) / threads;
        workers.emplace_back([&, lo, hi] {
            try {
                for (int i = lo; i < hi; ++i)
                    body(i);
            } catch (...) {
                std::lock_guard lock(failureMutex);
                if (!failure)
                    failure = std::current_exception();
            }
        });
    }
    for (auto& w : workers)
        w.join();
    if (failure)
        std::rethrow_exception(failure);
}

}  // namespace cornrow::core
