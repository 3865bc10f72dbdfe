// Parsing numbers given on the command line ("45,30", "512x512", "7"), with messages that
// name the option and the text.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "render/material/btf_sampling.hpp"
#include "spectral/error.hpp"  // format_fixed, which callers of these take from here

namespace spax::cli {

double parse_real(const std::string& text, const std::string& option);
std::size_t parse_count(const std::string& text, const std::string& option);
// "a,b,c" → {a, b, c}; exactly `count` finite numbers.
std::vector<double> parse_reals(const std::string& text, std::size_t count, const std::string& option);
// "WxH" → {W, H}.
std::pair<std::size_t, std::size_t> parse_size(const std::string& text, const std::string& option);
std::vector<std::string> split_list(const std::string& text, char separator = ',');
// "on" → true, "off" → false; InputError naming the option otherwise.
bool parse_on_off(const std::string& text, const std::string& option);
// "dome1" (Bonn's 151 directions) or rings "θ:count[:offset],…" in degrees, e.g.
// "0:1,30:8,60:12:15"; inclinations ascending in [0, 90), counts 1..360.
std::vector<DirectionRing> parse_ring_sampling(const std::string& text, const std::string& option);

}  // namespace spax::cli
