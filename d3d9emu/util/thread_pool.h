// A persistent pool of worker threads that runs "for each index in [0, n)" jobs.
// The caller takes part in the work, so a pool of one thread is the calling thread alone.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace d3d9emu {

class ThreadPool {
public:
    explicit ThreadPool(unsigned threadCount); // 0: one per hardware thread
    ~ThreadPool();
    ThreadPool(const ThreadPool &) = delete;
    ThreadPool &operator=(const ThreadPool &) = delete;

    unsigned threadCount() const { return unsigned(workers_.size()) + 1; }

    // Calls job(i) for every i in [0, count), spread over the workers; returns when all are done.
    void forEach(unsigned count, const std::function<void(unsigned)> &job);

    // Calls job(begin, end) over [0, count) cut into a few ranges a thread (each a multiple
    // of `granule` long but the last); below `minimum` items, the calling thread does all.
    void forRanges(uint32_t count, uint32_t minimum, uint32_t granule,
                   const std::function<void(uint32_t, uint32_t)> &job);

private:
    void workerLoop();
    void runJobs(std::unique_lock<std::mutex> &lock);

    std::vector<std::thread> workers_;
    std::mutex mutex_;
    std::condition_variable wake_;
    std::condition_variable done_;
    const std::function<void(unsigned)> *job_ = nullptr;
    unsigned count_ = 0;
    unsigned next_ = 0;
    unsigned active_ = 0;
    unsigned generation_ = 0;
    bool stop_ = false;
};

} // namespace d3d9emu
