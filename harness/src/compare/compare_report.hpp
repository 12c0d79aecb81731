// What `clusterlab compare` writes: the terminal table, the Markdown summary
// for CI pages and compare.json. Formats a Comparison; judges nothing.
#pragma once

#include "compare/comparison.hpp"

#include <map>
#include <string>

namespace clusterlab {

std::string compareText(const Comparison& result, const std::string& base, const std::string& fresh);
std::string compareMarkdown(const Comparison& result, const std::string& base, const std::string& fresh);
std::string compareJson(const Comparison& result, const std::string& base, const std::string& fresh,
                        const std::map<std::string, double>& tolerances);

}  // namespace clusterlab
