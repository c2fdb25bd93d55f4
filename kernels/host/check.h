#pragma once
// OpenCL status codes turned into exceptions that name the code and the call that failed.

#include <string>

#include "kernels/host/error.h"
#include "kernels/host/opencl.h"

namespace reel {

class ClError : public Error {
  public:
    ClError(cl_int code, const std::string& call);
    cl_int code() const { return code_; }

  private:
    cl_int code_;
};

// A kernel source that failed to compile: the message carries the whole build log.
class ClBuildError : public Error {
  public:
    using Error::Error;
};

const char* cl_error_name(cl_int code);  // "CL_OUT_OF_RESOURCES", or "CL_UNKNOWN_ERROR"

// Throws ClError unless code is CL_SUCCESS. `call` names the API call and its subject,
// e.g. "clEnqueueNDRangeKernel(bin_large)".
inline void check_cl(cl_int code, const char* call) {
    if (code != CL_SUCCESS) throw ClError(code, call);
}
inline void check_cl(cl_int code, const std::string& call) {
    if (code != CL_SUCCESS) throw ClError(code, call);
}

}  // namespace reel
