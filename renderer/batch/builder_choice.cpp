#include "renderer/batch/builder_choice.h"

#include <algorithm>
#include <utility>

#include "kernels/host/error.h"
#include "renderer/util/median.h"

namespace reel {
namespace {

// The median of one field over the samples.
template <typename T, typename Field>
double median_of(const std::deque<T>& samples, Field field) {
    std::vector<double> v;
    v.reserve(samples.size());
    for (const T& s : samples) v.push_back(s.*field);
    return median(std::move(v));
}

template <typename T>
void push_bounded(std::deque<T>& q, const T& value, int window) {
    q.push_back(value);
    while (static_cast<int>(q.size()) > std::max(window, 1)) q.pop_front();
}

}  // namespace

double predicted_frame_ms(const BuilderCosts& costs, const FrameDemand& demand) {
    return (costs.ns_per_triangle * demand.triangles + costs.ns_per_ray * demand.rays.total()) *
           1e-6;
}

const std::string& cheapest_builder(const std::vector<CandidateCosts>& candidates,
                                    const FrameDemand& demand) {
    REEL_CHECK(!candidates.empty());
    const CandidateCosts* best = &candidates.front();
    for (const CandidateCosts& c : candidates)
        if (predicted_frame_ms(c.costs, demand) < predicted_frame_ms(best->costs, demand))
            best = &c;
    return best->builder;
}

BuilderChoice::BuilderChoice(std::vector<std::string> candidates)
    : BuilderChoice(std::move(candidates), Settings{}) {}

BuilderChoice::BuilderChoice(std::vector<std::string> candidates, Settings settings)
    : candidates_(std::move(candidates)), settings_(settings) {
    REEL_CHECK(!candidates_.empty());
    for (const std::string& c : candidates_) REEL_CHECK(history_.emplace(c, History{}).second);
}

std::string BuilderChoice::choose(double triangles, const RayCounts& bound) const {
    const std::string* untried = nullptr;  // the unlearned candidate that built the fewest
    for (const std::string& c : candidates_)
        if (history_.at(c).recent.empty() &&
            (!untried || history_.at(c).built < history_.at(*untried).built))
            untried = &c;
    if (untried) return *untried;
    if (settings_.remeasure_after > 0) {
        // The candidate unused the longest, when that is too long.
        const std::string* stalest = nullptr;
        for (const std::string& c : candidates_)
            if (!stalest || history_.at(c).last_frame < history_.at(*stalest).last_frame)
                stalest = &c;
        if (recorded_ - 1 - history_.at(*stalest).last_frame >= settings_.remeasure_after)
            return *stalest;
    }
    std::vector<CandidateCosts> known;
    for (const std::string& c : candidates_) {
        CandidateCosts k{c, {}};
        costs(c, k.costs);
        known.push_back(k);
    }
    return cheapest_builder(known, demand(triangles, bound));
}

void BuilderChoice::record(const FrameMeasurement& m) {
    const auto it = history_.find(m.builder);
    if (it == history_.end() || !(m.triangles > 0)) return;
    push_bounded(fractions_, bound_fractions(m.rays, m.bound), settings_.window);
    History& h = it->second;
    h.last_frame = recorded_++;
    if (++h.built <= settings_.warmup_frames) return;
    BuilderCosts c;
    c.ns_per_triangle = (m.build_ms + m.layout_ms) * 1e6 / m.triangles;
    const double rays = m.rays.total();
    c.ns_per_ray = rays > 0 ? std::max(m.trace_ms - m.layout_ms, 0.0) * 1e6 / rays : 0.0;
    push_bounded(h.recent, c, settings_.window);
}

FrameDemand BuilderChoice::demand(double triangles, const RayCounts& bound) const {
    return {triangles, predicted_rays(bound, ray_fractions())};
}

bool BuilderChoice::costs(const std::string& builder, BuilderCosts& out) const {
    const auto it = history_.find(builder);
    if (it == history_.end() || it->second.recent.empty()) return false;
    out.ns_per_triangle = median_of(it->second.recent, &BuilderCosts::ns_per_triangle);
    out.ns_per_ray = median_of(it->second.recent, &BuilderCosts::ns_per_ray);
    return true;
}

RayCounts BuilderChoice::ray_fractions() const {
    if (fractions_.empty()) return {1, 1, 1};
    return {median_of(fractions_, &RayCounts::primary), median_of(fractions_, &RayCounts::shadow),
            median_of(fractions_, &RayCounts::secondary)};
}

}  // namespace reel
