// Private: the threads that help TransformTree::update() with large updates, parked between
// updates instead of started for each one (a thread start costs tens of microseconds, as much as
// a whole dirty frame).
//
// run() splits nothing itself: it hands out chunk indices 0..count-1 from one atomic counter to
// the calling thread and to every worker that is awake. The caller never waits for a worker to
// wake up: on a busy machine it may simply do every chunk itself, and a worker that wakes late
// finds the job closed and parks again. It waits only for the chunks a worker has taken, so the
// result is the same whoever computed what (each chunk's work must not depend on which thread
// runs it or on other chunks).
//
// Waking a parked thread takes the system 20 to 60 us on a virtual machine, as long as a whole
// dirty frame of a large tree. So a worker spins for a while (`spin`, bounded) before it parks:
// after its share of a run(), for the next one, and after expect(), which wakes the workers
// when the caller knows a run() is coming (enough nodes moved). A spinning worker yields to
// other threads between short bursts of pause instructions.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <thread>
#include <vector>

namespace sg {

class UpdateWorkers {
  public:
    using ChunkFn = void (*)(void* context,
                             std::size_t chunk) noexcept;  // a throw would end a worker

    // Starts `workers` threads (fewer if the system refuses some: workers() says how many).
    explicit UpdateWorkers(unsigned workers);
    ~UpdateWorkers();
    UpdateWorkers(const UpdateWorkers&) = delete;
    UpdateWorkers& operator=(const UpdateWorkers&) = delete;

    unsigned workers() const { return unsigned(threads_.size()); }

    // Runs fn(context, c) once for every c in 0..count-1, on this thread and the awake workers;
    // returns when all have run. Returns how many threads took part (1: the caller alone). The
    // workers that took part spin up to `spin` for the next run() before they park.
    unsigned run(std::size_t count, ChunkFn fn, void* context, std::chrono::microseconds spin = {});

    // A run() is likely soon: parked workers wake now and spin up to `spin` for it.
    void expect(std::chrono::microseconds spin);

  private:
    void work();
    // Spins until a run() or stop comes, or `budget` has passed.
    void spinForJob(std::size_t seen, std::chrono::microseconds budget) const;

    std::vector<std::thread> threads_;
    std::mutex mutex_;
    std::condition_variable wake_;  // a new job, an expect(), or stop
    // Written under mutex_; the atomic ones are also read by spinning workers without it.
    std::atomic<std::size_t> generation_{0};  // one per job
    std::atomic<bool> stop_{false};
    std::size_t expected_ = 0;  // one per expect()
    std::chrono::microseconds spin_{0};
    bool open_ = false;    // workers may still join the current job
    unsigned joined_ = 0;  // workers that joined it
    ChunkFn fn_ = nullptr;
    void* context_ = nullptr;
    std::size_t count_ = 0;
    // The next chunk to take; only read and written inside an open job.
    std::atomic<std::size_t> next_{0};
    // Workers inside the current job: raised under mutex_ while it is open, lowered (release)
    // when one leaves. The caller spins on it rather than sleeping: on a virtual machine waking
    // a sleeping thread takes longer than the chunk it waits for.
    std::atomic<unsigned> busy_{0};
};

}  // namespace sg
