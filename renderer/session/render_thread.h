#pragma once
// The render thread of architecture.md "Threads": runs RenderSession::run() until destroyed.
#include <thread>

#include "session/render_session.h"
#include "session/thread_priority.h"

namespace quartet {

class RenderThread {
 public:
  // niceIncrement > 0 lowers the render thread's scheduling priority before it does any work
  // (lowerThreadPriority): the viewer's GUI thread then wins the core whenever it has a frame to
  // draw, and rendering keeps every cycle the GUI leaves.
  explicit RenderThread(RenderSession& session, int niceIncrement = 0)
      : session_(session), thread_([this, niceIncrement] {
          if (niceIncrement > 0) lowerThreadPriority(niceIncrement);
          session_.run();
        }) {}
  ~RenderThread() {
    session_.requestStop();
    thread_.join();
  }
  RenderThread(const RenderThread&) = delete;
  RenderThread& operator=(const RenderThread&) = delete;

 private:
  RenderSession& session_;
  std::thread thread_;
};

}  // namespace quartet
