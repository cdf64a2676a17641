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
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <thread>
#include <vector>

namespace sg {

class UpdateWorkers {
  public:
    using ChunkFn = void (*)(void* context, std::size_t chunk);

    // Starts `workers` threads (fewer if the system refuses some: workers() says how many).
    explicit UpdateWorkers(unsigned workers);
    ~UpdateWorkers();
    UpdateWorkers(const UpdateWorkers&) = delete;
    UpdateWorkers& operator=(const UpdateWorkers&) = delete;

    unsigned workers() const { return unsigned(threads_.size()); }

    // Runs fn(context, c) once for every c in 0..count-1, on this thread and the awake workers;
    // returns when all have run. Returns how many threads took part (1: the caller alone).
    unsigned run(std::size_t count, ChunkFn fn, void* context);

  private:
    void work();

    std::vector<std::thread> threads_;
    std::mutex mutex_;
    std::condition_variable wake_;  // a new job, or stop
    // Guarded by mutex_:
    std::size_t generation_ = 0;  // one per job
    bool open_ = false;           // workers may still join the current job
    unsigned joined_ = 0;         // workers that joined it
    bool stop_ = false;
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
