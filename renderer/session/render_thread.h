#pragma once
// The render thread of architecture.md "Threads": runs RenderSession::run() until destroyed.
#include <thread>

#include "session/render_session.h"

namespace quartet {

class RenderThread {
 public:
  explicit RenderThread(RenderSession& session)
      : session_(session), thread_([this] { session_.run(); }) {}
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
