#include "scene/update_workers.hpp"

namespace sg {

UpdateWorkers::UpdateWorkers(unsigned workers) {
    threads_.reserve(workers);
    for (unsigned i = 0; i < workers; ++i) {
        try {
            threads_.emplace_back([this] { work(); });
        } catch (...) {
            // No thread to be had (refused, or out of memory): the caller does the missing
            // ones' chunks. Catching only std::system_error would let std::bad_alloc out with
            // the threads already started still joinable, which ends the program.
            break;
        }
    }
}

UpdateWorkers::~UpdateWorkers() {
    {
        std::lock_guard lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    for (std::thread& thread : threads_)
        thread.join();
}

unsigned UpdateWorkers::run(std::size_t count, ChunkFn fn, void* context,
                            std::chrono::microseconds spin) {
    {
        std::lock_guard lock(mutex_);
        generation_.fetch_add(1, std::memory_order_relaxed);
        open_ = true;
        joined_ = 0;
        fn_ = fn;
        context_ = context;
        count_ = count;
        spin_ = spin;
        next_.store(0, std::memory_order_relaxed);
    }
    wake_.notify_all();
    for (std::size_t c; (c = next_.fetch_add(1, std::memory_order_relaxed)) < count;)
        fn(context, c);
    // Every chunk is taken. Close the job, so that a worker not in it yet stays out, and wait for
    // those in it to finish the chunks they took.
    unsigned joined = 0;
    {
        std::lock_guard lock(mutex_);
        open_ = false;
        joined = joined_;
    }
    for (int spins = 0; busy_.load(std::memory_order_acquire) != 0; ++spins) {
        if (spins >= 64)
            std::this_thread::yield();
    }
    return joined + 1;
}

void UpdateWorkers::expect(std::chrono::microseconds spin) {
    {
        std::lock_guard lock(mutex_);
        ++expected_;
        spin_ = spin;
    }
    wake_.notify_all();
}

void UpdateWorkers::spinForJob(std::size_t seen, std::chrono::microseconds budget) const {
    if (budget <= std::chrono::microseconds::zero())
        return;
    const auto deadline = std::chrono::steady_clock::now() + budget;
    for (;;) {
        // Some 5 us of pause instructions (which free the core's resources while they wait)
        // between looks at the clock and yields to whatever else wants this core.
        for (int i = 0; i < 128; ++i) {
            if (generation_.load(std::memory_order_relaxed) != seen ||
                stop_.load(std::memory_order_relaxed))
                return;
#if defined(__x86_64__) || defined(__i386__)
            __builtin_ia32_pause();
#endif
        }
        if (std::chrono::steady_clock::now() >= deadline)
            return;
        std::this_thread::yield();
    }
}

void UpdateWorkers::work() {
    std::size_t seen = 0, expectedSeen = 0;
    std::unique_lock lock(mutex_);
    for (;;) {
        wake_.wait(lock, [&] { return stop_ || generation_ != seen || expected_ != expectedSeen; });
        if (stop_)
            return;
        const std::chrono::microseconds spin = spin_;
        expectedSeen = expected_;
        if (generation_ == seen) {  // an expect(): a job is coming
            lock.unlock();
            spinForJob(seen, spin);
            lock.lock();
            continue;
        }
        seen = generation_;
        if (!open_)
            continue;  // woke after the caller had done it all
        busy_.fetch_add(1, std::memory_order_relaxed);
        ++joined_;
        const ChunkFn fn = fn_;
        void* const context = context_;
        const std::size_t count = count_;
        lock.unlock();
        for (std::size_t c; (c = next_.fetch_add(1, std::memory_order_relaxed)) < count;)
            fn(context, c);
        busy_.fetch_sub(1, std::memory_order_release);
        spinForJob(seen, spin);
        lock.lock();
    }
}

}  // namespace sg
