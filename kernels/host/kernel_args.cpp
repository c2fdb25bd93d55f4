#include "kernels/host/kernel_args.h"

#include "kernels/host/error.h"

namespace reel {
namespace {

std::string address_name(cl_kernel_arg_address_qualifier a) {
    switch (a) {
        case CL_KERNEL_ARG_ADDRESS_GLOBAL:
            return "__global";
        case CL_KERNEL_ARG_ADDRESS_LOCAL:
            return "__local";
        case CL_KERNEL_ARG_ADDRESS_CONSTANT:
            return "__constant";
        default:
            return "__private";
    }
}

std::string describe(const KernelArgSpec& s) {
    return address_name(s.address) + (s.pointee_const ? " const " : " ") + s.type_name;
}

}  // namespace

void check_kernel_args(const cl::Kernel& kernel, const std::vector<KernelArgSpec>& specs) {
    const std::string name = kernel.getInfo<CL_KERNEL_FUNCTION_NAME>();
    const cl_uint declared = kernel.getInfo<CL_KERNEL_NUM_ARGS>();
    if (declared != specs.size())
        throw InternalError("kernel " + name + " declares " + std::to_string(declared) +
                            " arguments; the host binds " + std::to_string(specs.size()));
    for (cl_uint i = 0; i < declared; ++i) {
        KernelArgSpec actual;
        cl_int status = kernel.getArgInfo(i, CL_KERNEL_ARG_TYPE_NAME, &actual.type_name);
        check_cl(status, "clGetKernelArgInfo(" + name + ", arg " + std::to_string(i) +
                             "; the program needs -cl-kernel-arg-info)");
        while (!actual.type_name.empty() && actual.type_name.back() == '\0')
            actual.type_name.pop_back();
        check_cl(kernel.getArgInfo(i, CL_KERNEL_ARG_ADDRESS_QUALIFIER, &actual.address),
                 "clGetKernelArgInfo(" + name + ")");
        cl_kernel_arg_type_qualifier qualifier = 0;
        check_cl(kernel.getArgInfo(i, CL_KERNEL_ARG_TYPE_QUALIFIER, &qualifier),
                 "clGetKernelArgInfo(" + name + ")");
        // A by-value argument's own const is no part of the host's contract.
        actual.pointee_const = actual.address != CL_KERNEL_ARG_ADDRESS_PRIVATE &&
                               (qualifier & CL_KERNEL_ARG_TYPE_CONST) != 0;
        const KernelArgSpec& bound = specs[i];
        if (actual.type_name != bound.type_name || actual.address != bound.address ||
            actual.pointee_const != bound.pointee_const)
            throw InternalError("kernel " + name + " argument " + std::to_string(i) +
                                " is declared " + describe(actual) + "; the host binds " +
                                describe(bound));
    }
}

}  // namespace reel
