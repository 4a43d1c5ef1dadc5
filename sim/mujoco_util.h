#pragma once
// Owning wrappers for MuJoCo's C objects, and error handling that never blocks a headless run.

#include <mujoco/mujoco.h>

#include <memory>
#include <stdexcept>
#include <string>

namespace followsim {

struct MjModelDeleter { void operator()(mjModel* m) const { mj_deleteModel(m); } };
struct MjDataDeleter { void operator()(mjData* d) const { mj_deleteData(d); } };
using MjModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;
using MjDataPtr = std::unique_ptr<mjData, MjDataDeleter>;

class MujocoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Installs mju_user_error / mju_user_warning handlers (once per process). MuJoCo 2.2.2's default
// error handler waits for a key press; ours records the message instead. Errors cannot be thrown
// through MuJoCo's C frames, so callers check with throwIfMujocoFailed() after a call.
void installMujocoHandlers();
// Throws MujocoError with the recorded message, prefixed with `what`, if MuJoCo reported an error
// since the last check; warnings are kept for lastMujocoWarning().
void throwIfMujocoFailed(const std::string& what);
std::string lastMujocoWarning();

// Compiles MJCF text as if it were the file `virtual_path`: relative <include> and asset paths
// resolve against that file's folder, which must exist (the file itself need not). Throws
// MujocoError with MuJoCo's parser message.
MjModelPtr loadModelFromXml(const std::string& xml_text, const std::string& virtual_path);

}  // namespace followsim
