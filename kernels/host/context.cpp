#include "kernels/host/context.h"

#include <dirent.h>
#include <dlfcn.h>
#include <sys/mman.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <fstream>

#include "kernels/host/kernel_source.h"

// LeakSanitizer and PoCL, in AddressSanitizer builds only (REEL_SANITIZE, .ci/sanitize).
// PoCL 3.1 never frees about 5 MB in about 9000 allocations made by libpocl and its
// JIT-compiled kernels; LSan reports them at exit and fails every process that built a kernel.
// So a process that has loaded the OpenCL platforms skips LSan's end-of-process check, and
// every other process (the loader tests, the fuzzers, CLI runs that never touch a device)
// keeps it. LSan calls __lsan_is_turned_off() in that check and nowhere else (CheckForLeaks in
// compiler-rt 14, Debian 12's clang), so the value it sees is the one at exit.
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define REEL_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define REEL_ASAN 1
#endif
#ifdef REEL_ASAN
#include <sanitizer/lsan_interface.h>

#include <atomic>

namespace {
std::atomic<bool> opencl_platforms_loaded{false};
}
extern "C" int __lsan_is_turned_off() { return opencl_platforms_loaded ? 1 : 0; }
#endif

namespace reel {
namespace {

// The ICD file (in OCL_ICD_VENDORS, else /etc/OpenCL/vendors) whose library gave `platform`,
// so that `device.platform: pocl` can name it as the file does. Each file names a library the
// loader has opened; dlopen with RTLD_NOLOAD only looks that library up, and its own
// clIcdGetPlatformIDsKHR (the entry point the loader itself calls) says whether the platform
// is its. Empty when none is (no ICD loader,
// as under the oclgrind wrapper, which preloads its runtime instead).
std::string icd_file_of(cl_platform_id platform) {
    const char* env = std::getenv("OCL_ICD_VENDORS");
    const std::string dir = env && *env ? env : "/etc/OpenCL/vendors";
    DIR* listing = opendir(dir.c_str());
    if (listing == nullptr) return "";
    using GetIds = cl_int (*)(cl_uint, cl_platform_id*, cl_uint*);
    std::string found;
    while (const dirent* entry = readdir(listing)) {
        const std::string file = entry->d_name;
        if (file.size() < 5 || file.compare(file.size() - 4, 4, ".icd") != 0) continue;
        std::ifstream in(dir + "/" + file);
        std::string library;
        std::getline(in, library);
        while (!library.empty() && std::isspace(static_cast<unsigned char>(library.back())))
            library.pop_back();
        void* handle = library.empty() ? nullptr : dlopen(library.c_str(), RTLD_LAZY | RTLD_NOLOAD);
        if (handle == nullptr) continue;
        // Exported by name (Mesa) or only through the extension query (PoCL), as the ICD
        // loader looks it up.
        auto get_ids = reinterpret_cast<GetIds>(dlsym(handle, "clIcdGetPlatformIDsKHR"));
        if (get_ids == nullptr) {
            using GetAddress = void* (*)(const char*);
            if (auto lookup =
                    reinterpret_cast<GetAddress>(dlsym(handle, "clGetExtensionFunctionAddress")))
                get_ids = reinterpret_cast<GetIds>(lookup("clIcdGetPlatformIDsKHR"));
        }
        cl_uint count = 0;
        if (get_ids && get_ids(0, nullptr, &count) == CL_SUCCESS && count > 0) {
            std::vector<cl_platform_id> ids(count);
            if (get_ids(count, ids.data(), nullptr) == CL_SUCCESS &&
                std::find(ids.begin(), ids.end(), platform) != ids.end())
                found = file;
        }
        dlclose(handle);
        if (!found.empty()) break;
    }
    closedir(listing);
    return found;
}

// getInfo strings may carry the C terminator; keep names printable.
void trim_terminator(std::string& s) {
    while (!s.empty() && s.back() == '\0') s.pop_back();
}

// The platform's part of a DeviceDescription.
DeviceDescription describe_platform(const cl::Platform& platform) {
    DeviceDescription d;
    d.platform = platform.getInfo<CL_PLATFORM_NAME>();
    d.vendor = platform.getInfo<CL_PLATFORM_VENDOR>();
    d.icd_file = icd_file_of(platform());
    trim_terminator(d.platform);
    trim_terminator(d.vendor);
    return d;
}

// `platform` (describe_platform) with the device's fields filled in.
DeviceDescription describe(DeviceDescription d, const cl::Device& device) {
    d.name = device.getInfo<CL_DEVICE_NAME>();
    const cl_device_type type = device.getInfo<CL_DEVICE_TYPE>();
    d.is_gpu = (type & CL_DEVICE_TYPE_GPU) != 0;
    d.is_cpu = (type & CL_DEVICE_TYPE_CPU) != 0;
    d.compute_units = device.getInfo<CL_DEVICE_MAX_COMPUTE_UNITS>();
    d.global_mem_bytes = device.getInfo<CL_DEVICE_GLOBAL_MEM_SIZE>();
    d.local_mem_bytes = device.getInfo<CL_DEVICE_LOCAL_MEM_SIZE>();
    d.max_alloc_bytes = device.getInfo<CL_DEVICE_MAX_MEM_ALLOC_SIZE>();
    d.max_work_group_size = device.getInfo<CL_DEVICE_MAX_WORK_GROUP_SIZE>();
    d.version = device.getInfo<CL_DEVICE_VERSION>();
    d.opencl_c_version = device.getInfo<CL_DEVICE_OPENCL_C_VERSION>();
    d.driver_version = device.getInfo<CL_DRIVER_VERSION>();
    d.correctly_rounded_divide_sqrt =
        (device.getInfo<CL_DEVICE_SINGLE_FP_CONFIG>() & CL_FP_CORRECTLY_ROUNDED_DIVIDE_SQRT) != 0;
    d.fp64 = device.getInfo<CL_DEVICE_EXTENSIONS>().find("cl_khr_fp64") != std::string::npos;
    for (std::string* s : {&d.name, &d.version, &d.opencl_c_version, &d.driver_version})
        trim_terminator(*s);
    return d;
}

// REEL_HUGE_PAGES=0 turns the huge-page backing of CPU-device buffers off (to compare).
bool huge_pages_from_environment() {
    const char* value = std::getenv("REEL_HUGE_PAGES");
    return value == nullptr || std::string(value) != "0";
}

std::optional<std::string> device_override_from_environment() {
    const char* value = std::getenv("REEL_DEVICE");
    if (!value) return std::nullopt;
    return std::string(value);
}

}  // namespace

std::vector<ClPlatformEntry> enumerate_cl_platforms() {
#ifdef REEL_ASAN
    opencl_platforms_loaded = true;
#endif
    std::vector<cl::Platform> platforms;
    const cl_int status = cl::Platform::get(&platforms);
    // The ICD loader reports "no platforms" as an error code; that is an empty list to us.
    if (status == CL_PLATFORM_NOT_FOUND_KHR || platforms.empty()) return {};
    check_cl(status, "clGetPlatformIDs");
    std::vector<ClPlatformEntry> entries;
    for (const auto& platform : platforms) {
        ClPlatformEntry entry;
        entry.platform = describe_platform(platform);  // the ICD file lookup, once a platform
        std::vector<cl::Device> devices;
        const cl_int dstatus = platform.getDevices(CL_DEVICE_TYPE_ALL, &devices);
        if (dstatus != CL_DEVICE_NOT_FOUND) check_cl(dstatus, "clGetDeviceIDs");
        for (const auto& device : devices)
            entry.devices.push_back({platform, device, describe(entry.platform, device)});
        entries.push_back(std::move(entry));
    }
    return entries;
}

DeviceChoice choose_cl_device(const std::vector<ClPlatformEntry>& platforms,
                              const DeviceRequest& request) {
    std::vector<DeviceDescription> devices, idle;
    for (const ClPlatformEntry& p : platforms) {
        if (p.devices.empty()) idle.push_back(p.platform);
        for (const ClDeviceEntry& e : p.devices) devices.push_back(e.description);
    }
    return choose_device(devices, request, device_override_from_environment(), idle);
}

const ClDeviceEntry& device_at(const std::vector<ClPlatformEntry>& platforms, std::size_t index) {
    for (const ClPlatformEntry& p : platforms) {
        if (index < p.devices.size()) return p.devices[index];
        index -= p.devices.size();
    }
    throw Error("device index " + std::to_string(index) + " is past the last device");
}

ClContext::ClContext(const DeviceRequest& requested, KernelArgChecks checks)
    : check_kernel_args_(checks == KernelArgChecks::on) {
    const std::vector<ClPlatformEntry> platforms = enumerate_cl_platforms();
    const DeviceChoice choice = choose_cl_device(platforms, requested);
    entry_ = device_at(platforms, choice.index);
    warning_ = choice.warning;
    huge_pages_ = entry_.description.is_cpu && huge_pages_from_environment();

    cl_int status = CL_SUCCESS;
    context_ = cl::Context(entry_.device, nullptr, nullptr, nullptr, &status);
    check_cl(status, "clCreateContext(" + entry_.description.name + ")");
    queue_ = cl::CommandQueue(context_, entry_.device, CL_QUEUE_PROFILING_ENABLE, &status);
    check_cl(status, "clCreateCommandQueue(" + entry_.description.name + ")");
    readback_queue_ = cl::CommandQueue(context_, entry_.device, 0, &status);
    check_cl(status, "clCreateCommandQueue(" + entry_.description.name + ", readback)");
}

std::string ClContext::build_options(const std::string& defines) const {
    // OpenCL C 1.2 is what PoCL offers; NVIDIA and AMD accept it too. The divide option
    // makes float division match the host's IEEE result, which keeps device-built BVHs
    // byte-identical to the binned-cpu builder's.
    std::string options = "-cl-std=CL1.2";
    if (entry_.description.correctly_rounded_divide_sqrt)
        options += " -cl-fp32-correctly-rounded-divide-sqrt";
    // clang's __builtin_prefetch lowers to llvm.prefetch, which PoCL's CPU code generator
    // turns into a prefetch instruction; SPIR-V (rusticl) and Oclgrind's interpreter have no
    // such intrinsic and fail the program, though every clang front end has the builtin.
    if (implementation_of(entry_.description) == ClImplementation::pocl)
        options += " -D REEL_PREFETCH";
    if (check_kernel_args_) options += " -cl-kernel-arg-info";
    if (!defines.empty()) options += " " + defines;
    return options;
}

std::set<std::string> ClContext::kernels_of_built_programs() const {
    std::set<std::string> names;
    for (const auto& [key, program] : programs_) {
        std::string list;
        check_cl(program.getInfo(CL_PROGRAM_KERNEL_NAMES, &list), "clGetProgramInfo(kernel names)");
        std::size_t start = 0;
        while (start < list.size()) {
            std::size_t end = list.find(';', start);
            if (end == std::string::npos) end = list.size();
            std::string name = list.substr(start, end - start);
            while (!name.empty() && (name.back() == '\0' || name.back() == ' ')) name.pop_back();
            if (!name.empty()) names.insert(name);
            start = end + 1;
        }
    }
    return names;
}

void ClContext::note_kernel_args_checked(const cl::Kernel& kernel) {
    checked_kernels_.insert(kernel.getInfo<CL_KERNEL_FUNCTION_NAME>());
}

const cl::Program& ClContext::program(const std::string& path, const std::string& defines) {
    const std::string options = build_options(defines);
    const std::string key = path + "\n" + options;
    if (auto it = programs_.find(key); it != programs_.end()) return it->second;

    return build_program(key, "kernel " + path, expand_kernel_source(path), options);
}

const cl::Program& ClContext::program_from_source(const std::string& name,
                                                  const std::string& source,
                                                  const std::string& defines) {
    const std::string options = build_options(defines);
    const std::string key = "(" + name + ")\n" + options;
    if (auto it = programs_.find(key); it != programs_.end()) return it->second;
    return build_program(key, name, source, options);
}

const cl::Program& ClContext::build_program(const std::string& key, const std::string& what,
                                            const std::string& source, const std::string& options) {
    cl_int status = CL_SUCCESS;
    cl::Program program(context_, source, false, &status);
    check_cl(status, "clCreateProgramWithSource(" + what + ")");
    status = program.build(std::vector<cl::Device>{entry_.device}, options.c_str());
    if (status != CL_SUCCESS) {
        std::string log;
        program.getBuildInfo(entry_.device, CL_PROGRAM_BUILD_LOG, &log);
        while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
        throw ClBuildError(what + " failed to compile (" + cl_error_name(status) +
                           ", options: " + options + "); build log:\n" + log);
    }
    return programs_.emplace(key, std::move(program)).first->second;
}

cl::Kernel ClContext::kernel(const std::string& path, const std::string& name,
                             const std::string& defines) {
    cl_int status = CL_SUCCESS;
    cl::Kernel k(program(path, defines), name.c_str(), &status);
    check_cl(status, "clCreateKernel(" + path + ": " + name + ")");
    return k;
}

cl::Buffer ClContext::buffer(std::size_t bytes, cl_mem_flags flags) {
    if (huge_pages_ && bytes >= kHugePageBytes) return huge_page_buffer(bytes, flags);
    cl_int status = CL_SUCCESS;
    cl::Buffer b(context_, flags, bytes == 0 ? 1 : bytes, nullptr, &status);
    check_cl(status, "clCreateBuffer(" + std::to_string(bytes) + " bytes)");
    return b;
}

cl::Buffer ClContext::huge_page_buffer(std::size_t bytes, cl_mem_flags flags) {
    const std::size_t rounded = (bytes + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes;
    void* memory = std::aligned_alloc(kHugePageBytes, rounded);
    if (memory == nullptr)
        throw ClError(CL_OUT_OF_HOST_MEMORY,
                      "aligned_alloc(" + std::to_string(rounded) + " bytes) for a buffer");
    // Only a hint: with transparent huge pages set to 'never' it changes nothing, and a kernel
    // without them refuses it (EINVAL); the buffer then has 4 KiB pages like any allocation.
    madvise(memory, rounded, MADV_HUGEPAGE);
    cl_int status = CL_SUCCESS;
    cl::Buffer b(context_, flags | CL_MEM_USE_HOST_PTR, bytes, memory, &status);
    if (status != CL_SUCCESS) {
        std::free(memory);
        check_cl(status, "clCreateBuffer(" + std::to_string(bytes) + " bytes, host memory)");
    }
    // The memory lives as long as the buffer: freed once the runtime releases it.
    status = clSetMemObjectDestructorCallback(
        b(), [](cl_mem, void* p) { std::free(p); }, memory);
    if (status != CL_SUCCESS) {
        b = cl::Buffer();  // released now, so the memory can go
        std::free(memory);
        check_cl(status, "clSetMemObjectDestructorCallback");
    }
    return b;
}

cl::Event launch_kernel(cl::CommandQueue& queue, const cl::Kernel& kernel, std::size_t global,
                        std::size_t local) {
    const std::size_t rounded = (global + local - 1) / local * local;
    cl::Event event;
    const cl_int status = queue.enqueueNDRangeKernel(kernel, cl::NullRange,
                                                     cl::NDRange(rounded == 0 ? local : rounded),
                                                     cl::NDRange(local), nullptr, &event);
    if (status != CL_SUCCESS)
        check_cl(status,
                 "clEnqueueNDRangeKernel(" + kernel.getInfo<CL_KERNEL_FUNCTION_NAME>() + ")");
    return event;
}

double event_ms(const cl::Event& event) {
    cl_ulong start = 0, end = 0;
    check_cl(event.getProfilingInfo(CL_PROFILING_COMMAND_START, &start),
             "clGetEventProfilingInfo(START)");
    check_cl(event.getProfilingInfo(CL_PROFILING_COMMAND_END, &end),
             "clGetEventProfilingInfo(END)");
    return static_cast<double>(end - start) * 1e-6;
}

}  // namespace reel
