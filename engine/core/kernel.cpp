#include "engine/core/kernel.hpp"

#include <stdexcept>

namespace cellsim {

KernelType kernelFromName(std::string_view name) {
    if (name == "quartic") return KernelType::Quartic;
    if (name == "cubic_spline") return KernelType::CubicSpline;
    if (name == "wendland_c2") return KernelType::WendlandC2;
    throw std::invalid_argument("unknown kernel '" + std::string(name) + "'");
}

const char* kernelName(KernelType k) {
    switch (k) {
    case KernelType::CubicSpline: return "cubic_spline";
    case KernelType::WendlandC2: return "wendland_c2";
    case KernelType::Quartic: break;
    }
    return "quartic";
}

}  // namespace cellsim
