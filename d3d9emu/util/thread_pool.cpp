#include "util/thread_pool.h"

#include <algorithm>

namespace d3d9emu {

ThreadPool::ThreadPool(unsigned threadCount)
{
    if (threadCount == 0) threadCount = std::max(1u, std::thread::hardware_concurrency());
    for (unsigned i = 1; i < threadCount; ++i) workers_.emplace_back([this] { workerLoop(); });
}

ThreadPool::~ThreadPool()
{
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    for (std::thread &t : workers_) t.join();
}

// Takes indices until none are left; `lock` is held on entry and exit, released around each job.
void ThreadPool::runJobs(std::unique_lock<std::mutex> &lock)
{
    while (job_ && next_ < count_) {
        unsigned index = next_++;
        const std::function<void(unsigned)> *job = job_;
        ++active_;
        lock.unlock();
        (*job)(index);
        lock.lock();
        if (--active_ == 0 && next_ >= count_) done_.notify_all();
    }
}

void ThreadPool::workerLoop()
{
    std::unique_lock<std::mutex> lock(mutex_);
    unsigned seen = generation_;
    for (;;) {
        wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
        if (stop_) return;
        seen = generation_;
        runJobs(lock);
    }
}

void ThreadPool::forEach(unsigned count, const std::function<void(unsigned)> &job)
{
    if (count == 0) return;
    if (workers_.empty() || count == 1) {
        for (unsigned i = 0; i < count; ++i) job(i);
        return;
    }
    std::unique_lock<std::mutex> lock(mutex_);
    job_ = &job;
    count_ = count;
    next_ = 0;
    ++generation_;
    wake_.notify_all();
    runJobs(lock);
    done_.wait(lock, [&] { return next_ >= count_ && active_ == 0; });
    job_ = nullptr;
}

void ThreadPool::forRanges(uint32_t count, uint32_t minimum, uint32_t granule,
                           const std::function<void(uint32_t, uint32_t)> &job)
{
    if (threadCount() <= 1 || count < minimum) {
        job(0, count);
        return;
    }
    // A few ranges a thread, so that a slow one evens out.
    const unsigned jobs = threadCount() * 4;
    const uint32_t granules = (count + granule - 1) / granule;
    const uint32_t per = (granules + jobs - 1) / jobs * granule;
    forEach(jobs, [&](unsigned j) {
        const uint32_t begin = std::min(count, uint32_t(j) * per);
        const uint32_t end = std::min(count, begin + per);
        if (begin < end) job(begin, end);
    });
}

} // namespace d3d9emu
