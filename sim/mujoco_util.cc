#include "sim/mujoco_util.h"

#include <cstring>
#include <mutex>

namespace followsim {

namespace {
// MuJoCo calls these from C; they only record, never throw or wait.
std::mutex g_mutex;
std::string g_error;
std::string g_warning;

void onError(const char* msg) {
  std::lock_guard lock(g_mutex);
  g_error = msg;
}
void onWarning(const char* msg) {
  std::lock_guard lock(g_mutex);
  g_warning = msg;
}
}  // namespace

void installMujocoHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = onError;
    mju_user_warning = onWarning;
  });
}

void throwIfMujocoFailed(const std::string& what) {
  std::string error;
  {
    std::lock_guard lock(g_mutex);
    error.swap(g_error);
  }
  if (!error.empty()) throw MujocoError(what + ": MuJoCo error: " + error);
}

std::string lastMujocoWarning() {
  std::lock_guard lock(g_mutex);
  return g_warning;
}

MjModelPtr loadModelFromXml(const std::string& xml_text, const std::string& virtual_path) {
  installMujocoHandlers();
  // The VFS keeps only the file name, while includes resolve against the folder of the path
  // given to mj_loadXML: so the text can stand in for a file beside the world files.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), virtual_path.c_str(), static_cast<int>(xml_text.size())) != 0)
    throw MujocoError("cannot place the composed scene in MuJoCo's virtual file system");
  std::memcpy(vfs->filedata[vfs->nfile - 1], xml_text.data(), xml_text.size());
  char error[1024] = "";
  mjModel* m = mj_loadXML(virtual_path.c_str(), vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (!m) throw MujocoError(std::string("cannot compile the scene: ") + error);
  throwIfMujocoFailed("compiling the scene");
  return MjModelPtr(m);
}

}  // namespace followsim
