#include "renderer/bench/pareto.h"

#include <cmath>

namespace reel {
namespace {

bool dominates(const std::vector<double>& a, const std::vector<double>& b) {
    bool strictly = false;
    for (std::size_t k = 0; k < a.size(); ++k) {
        if (a[k] > b[k]) return false;
        if (a[k] < b[k]) strictly = true;
    }
    return strictly;
}

bool has_nan(const std::vector<double>& p) {
    for (const double v : p)
        if (std::isnan(v)) return true;
    return false;
}

}  // namespace

std::vector<bool> pareto_front(const std::vector<std::vector<double>>& points) {
    std::vector<bool> front(points.size(), true);
    for (std::size_t i = 0; i < points.size(); ++i) {
        if (has_nan(points[i])) {
            front[i] = false;
            continue;
        }
        for (std::size_t j = 0; j < points.size() && front[i]; ++j)
            if (j != i && !has_nan(points[j]) && dominates(points[j], points[i])) front[i] = false;
    }
    return front;
}

double round_significant(double value, int digits) {
    if (value == 0 || !std::isfinite(value)) return value;
    const double scale = std::pow(10.0, digits - 1 - std::floor(std::log10(std::abs(value))));
    return std::round(value * scale) / scale;
}

}  // namespace reel
