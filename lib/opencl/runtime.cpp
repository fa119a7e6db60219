#include "opencl/internal/runtime.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <mutex>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>

#include "opencl/internal/kernel_args.h"
#include "opencl/opencl_runtime.h"

namespace cm::opencl {

struct EmbeddedFile {
  const char* name;
  const char* text;
  std::size_t size;
};
extern const EmbeddedFile kEmbeddedFiles[];

namespace {

std::mutex& lock() {
  static std::mutex m;
  return m;
}

const EmbeddedFile* find_file(const std::string& name) {
  for (const EmbeddedFile* f = kEmbeddedFiles; f->name; ++f)
    if (name == f->name) return f;
  return nullptr;
}

// Inlines `#include "name"` lines from the embedded files; each file at most once (all
// kernel headers have include guards, this also keeps the source short).
void expand(const std::string& name, std::set<std::string>& seen, std::ostringstream& out) {
  if (!seen.insert(name).second) return;
  const EmbeddedFile* f = find_file(name);
  if (!f) throw std::runtime_error("OpenCL source '" + name + "' is not among the embedded kernels");
  static const std::regex include_re(R"(^\s*#\s*include\s*\"([^\"]+)\".*$)");
  std::istringstream in(std::string(f->text, f->size));
  std::string line;
  std::smatch m;
  while (std::getline(in, line)) {
    if (std::regex_match(line, m, include_re))
      expand(m[1], seen, out);
    else
      out << line << "\n";
  }
}

std::unique_ptr<Runtime> create_runtime() {
  std::vector<cl::Platform> platforms;
  if (cl::Platform::get(&platforms) != CL_SUCCESS || platforms.empty()) return nullptr;
  cl::Device chosen;
  cl::Platform chosen_platform;
  bool found = false;
  if (const char* env = std::getenv("CORTICOMAP_OPENCL_DEVICE")) {
    int p = 0, d = 0;
    if (std::sscanf(env, "%d:%d", &p, &d) == 2 && p >= 0 && p < static_cast<int>(platforms.size())) {
      std::vector<cl::Device> devs;
      platforms[p].getDevices(CL_DEVICE_TYPE_ALL, &devs);
      if (d >= 0 && d < static_cast<int>(devs.size())) {
        chosen = devs[d];
        chosen_platform = platforms[p];
        found = true;
      }
    }
  }
  for (cl_device_type type : {cl_device_type(CL_DEVICE_TYPE_GPU), cl_device_type(CL_DEVICE_TYPE_ALL)}) {
    for (auto& p : platforms) {
      if (found) break;
      std::vector<cl::Device> devs;
      if (p.getDevices(type, &devs) == CL_SUCCESS && !devs.empty()) {
        chosen = devs[0];
        chosen_platform = p;
        found = true;
      }
    }
  }
  if (!found) return nullptr;
  auto rt = std::make_unique<Runtime>();
  rt->device = chosen;
  rt->context = cl::Context(chosen);
  rt->queue = cl::CommandQueue(rt->context, chosen);
  rt->device_name = chosen_platform.getInfo<CL_PLATFORM_NAME>() + ": " + chosen.getInfo<CL_DEVICE_NAME>();
  rt->device_is_cpu = (chosen.getInfo<CL_DEVICE_TYPE>() & CL_DEVICE_TYPE_CPU) != 0;
  return rt;
}

// Probing the ICD loader can throw (cl::Error) or fail on broken installs: never let it escape.
std::unique_ptr<Runtime>& instance(bool& probed) {
  static std::unique_ptr<Runtime> rt;
  static bool done = false;
  if (!done) {
    done = true;
    try {
      rt = create_runtime();
    } catch (...) {
      rt.reset();
    }
  }
  probed = done;
  return rt;
}

}  // namespace

bool available() {
  std::lock_guard<std::mutex> g(lock());
  bool probed;
  return instance(probed) != nullptr;
}

Runtime& runtime() {
  std::lock_guard<std::mutex> g(lock());
  bool probed;
  auto& rt = instance(probed);
  if (!rt) throw std::runtime_error("no OpenCL platform with a device was found");
  return *rt;
}

std::string device_name() { return runtime().device_name; }

std::vector<std::string> program_files() {
  std::vector<std::string> files;
  for (const EmbeddedFile* f = kEmbeddedFiles; f->name; ++f) {
    const std::string name = f->name;
    if (name.size() > 3 && name.compare(name.size() - 3, 3, ".cl") == 0) files.push_back(name);
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string expanded_source(const std::string& file) {
  std::set<std::string> seen;
  std::ostringstream out;
  expand(file, seen, out);
  return out.str();
}

cl::Program& program(const std::string& file) {
  Runtime& rt = runtime();
  std::lock_guard<std::mutex> g(lock());
  static std::map<std::string, cl::Program> cache;
  auto it = cache.find(file);
  if (it != cache.end()) return it->second;
  cl::Program prog(rt.context, expanded_source(file));
  // No -cl-fast-relaxed-math: it lets log/sqrt lose accuracy that the 1e-4 agreement with the
  // double reference relies on. mad is harmless at the precision we promise.
  cl_int err = prog.build({rt.device}, "-cl-mad-enable -cl-no-signed-zeros");
  if (err != CL_SUCCESS) {
    std::string log = prog.getBuildInfo<CL_PROGRAM_BUILD_LOG>(rt.device);
    throw std::runtime_error("OpenCL build of " + file + " failed (" + std::to_string(err) + "):\n" + log);
  }
  return cache.emplace(file, prog).first->second;
}

void build_program(const std::string& file) {
  cl::Program& p = program(file);
  const std::string log = p.getBuildInfo<CL_PROGRAM_BUILD_LOG>(runtime().device);
  static const std::regex error_re(R"(\berror:)", std::regex::icase);
  if (std::regex_search(log, error_re))
    throw std::runtime_error("OpenCL build log of " + file + " reports an error:\n" + log);
}

cl::Kernel kernel(const std::string& file, const std::string& name) {
  cl::Program& p = program(file);
  std::lock_guard<std::mutex> g(lock());
  cl_int err = CL_SUCCESS;
  cl::Kernel k(p, name.c_str(), &err);
  check(err, "creating kernel " + name + " of " + file);
  return k;
}

void check(cl_int status, const std::string& what) {
  if (status != CL_SUCCESS) throw std::runtime_error("OpenCL error " + std::to_string(status) + " in " + what);
}

cl::Buffer upload_points(const PointsRef& points) {
  const PointMatrixF f = points.cast<float>();
  return upload(std::vector<float>(f.data(), f.data() + f.size()));
}

void read_floats(const cl::Buffer& buffer, size_t count, double* out, const std::string& what) {
  if (count == 0) return;
  std::vector<float> host(count);
  check(runtime().queue.enqueueReadBuffer(buffer, CL_TRUE, 0, sizeof(float) * count, host.data()), what);
  std::copy(host.begin(), host.end(), out);
}

void unmap_buffer(const cl::Buffer& buffer, const void* mapped, const std::string& what) {
  check(runtime().queue.enqueueUnmapMemObject(buffer, const_cast<void*>(mapped)), "unmapping " + what);
}

PointMatrix read_points(const cl::Buffer& buffer, size_t n) {
  PointMatrix out(n, 3);
  read_floats(buffer, 3 * n, out.data(), "reading points");
  return out;
}

size_t local_size(const cl::Kernel& k) {
  const Runtime& rt = runtime();
  size_t local = rt.device_is_cpu ? 64 : 128;
  size_t max_kernel = 0, multiple = 0;
  if (k.getWorkGroupInfo(rt.device, CL_KERNEL_WORK_GROUP_SIZE, &max_kernel) == CL_SUCCESS && max_kernel > 0)
    local = std::min(local, max_kernel);
  if (k.getWorkGroupInfo(rt.device, CL_KERNEL_PREFERRED_WORK_GROUP_SIZE_MULTIPLE, &multiple) == CL_SUCCESS &&
      multiple > 0 && multiple <= local)
    local = local / multiple * multiple;
  return std::max<size_t>(local, 1);
}

void launch(cl::Kernel& k, size_t items, const std::string& what) {
  if (items == 0) return;
  const size_t local = local_size(k);
  check(runtime().queue.enqueueNDRangeKernel(k, cl::NullRange, cl::NDRange(round_up(items, local)), cl::NDRange(local)),
        what);
}

}  // namespace cm::opencl
