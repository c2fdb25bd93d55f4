#pragma once
// Whole groups of `per` items that hold `n` items: how reel sizes its launches (the device
// builder's launch plan, renderer/trace's wide layout).

namespace reel {

constexpr long long ceil_div(long long n, long long per) { return (n + per - 1) / per; }

}  // namespace reel
