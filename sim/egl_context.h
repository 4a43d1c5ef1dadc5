#pragma once
// The process's one off-screen OpenGL context. EGL headers stay in the .cc.

#include <memory>
#include <stdexcept>
#include <string>

namespace followsim {

class EglError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class EglContext {
 public:
  // Creates a desktop-OpenGL context and makes it current on this thread. Tries, in order, an
  // EGL device with a GPU (NVIDIA) and Mesa's surfaceless platform (llvmpipe on a CPU); the
  // environment variable FOLLOWSIM_EGL_PLATFORM=device|surfaceless picks one. Throws EglError
  // naming every platform tried and why each failed.
  EglContext();
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  // "device" or "surfaceless", and the GL renderer string (e.g. "llvmpipe (LLVM 15.0.6, 256 bits)").
  const std::string& platform() const { return platform_; }
  const std::string& renderer() const { return renderer_; }

 private:
  struct Handles;
  std::unique_ptr<Handles> handles_;
  std::string platform_;
  std::string renderer_;
};

}  // namespace followsim

namespace followsim {
// The process's context, created on first use and kept until exit (one process, one context).
// Throws EglError on first use when it cannot start; later calls retry.
EglContext& processEglContext();
}  // namespace followsim
