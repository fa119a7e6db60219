#include "core/data_dir.h"

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <vector>

#include "core/input_error.h"

namespace cm {
namespace {

namespace fs = std::filesystem;

std::mutex& set_mutex() {
  static std::mutex m;
  return m;
}

std::string& set_dir() {
  static std::string dir;
  return dir;
}

bool is_directory(const std::string& dir) {
  std::error_code ec;
  return !dir.empty() && fs::is_directory(dir, ec);
}

// <folder of the running program>/../share/corticomap (Linux: /proc/self/exe), empty if unknown.
std::string next_to_program() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec || exe.empty()) return {};
  return (exe.parent_path().parent_path() / "share" / "corticomap").string();
}

}  // namespace

void set_data_directory(const std::string& dir) {
  const std::lock_guard<std::mutex> lock(set_mutex());
  set_dir() = dir;
}

std::string data_directory() {
  if (const char* env = std::getenv("CORTICOMAP_DATA_DIR"); env && *env) {
    if (!is_directory(env)) throw_input_error(env, 0, "CORTICOMAP_DATA_DIR names no directory");
    return env;
  }
  std::vector<std::string> tried;
  {
    const std::lock_guard<std::mutex> lock(set_mutex());
    if (!set_dir().empty()) {
      if (is_directory(set_dir())) return set_dir();
      tried.push_back(set_dir());
    }
  }
  std::string program = next_to_program();
  if (is_directory(program)) return program;
  if (!program.empty()) tried.push_back(program);
#ifdef CM_INSTALL_DATA_DIR
  if (is_directory(CM_INSTALL_DATA_DIR)) return CM_INSTALL_DATA_DIR;
  tried.push_back(CM_INSTALL_DATA_DIR);
#endif
  std::string list;
  for (const std::string& t : tried) list += (list.empty() ? "" : ", ") + t;
  throw_input_error("CORTICOMAP_DATA_DIR", 0,
                    "no corticomap data directory found (looked in: " + list +
                        "); set CORTICOMAP_DATA_DIR to the folder holding coils/ and robots/");
}

std::string data_path(const std::string& relative) { return data_directory() + "/" + relative; }

}  // namespace cm
