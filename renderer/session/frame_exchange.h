#pragma once
// The render thread's hand-over of frames to the GUI (architecture.md "Threads"): the render
// thread builds the next frame on its own, then swaps a pointer in under a short lock and raises
// an atomic flag. The GUI checks the flag without locking and takes the pointer only when it is
// set; the frame it holds stays valid and unchanged while the next one is built (two live
// buffers, the published one and the one in progress).
#include <atomic>
#include <memory>
#include <mutex>

#include "session/stats_snapshot.h"

namespace quartet {

class FrameExchange {
 public:
  void publish(std::shared_ptr<const SessionFrame> frame) {
    {
      std::lock_guard lock(mutex_);
      latest_.swap(frame);
    }
    fresh_.store(true, std::memory_order_release);
    // The previous frame, if the GUI no longer holds it, is freed here, outside the lock.
  }

  // The newest frame if one was published since the last call, else null. Never blocks on an
  // iteration: the lock only guards a pointer copy.
  std::shared_ptr<const SessionFrame> takeIfNew() {
    if (!fresh_.exchange(false, std::memory_order_acq_rel)) return nullptr;
    std::lock_guard lock(mutex_);
    return latest_;
  }

  std::shared_ptr<const SessionFrame> latest() const {
    std::lock_guard lock(mutex_);
    return latest_;
  }

 private:
  mutable std::mutex mutex_;
  std::shared_ptr<const SessionFrame> latest_;
  std::atomic<bool> fresh_{false};
};

}  // namespace quartet
