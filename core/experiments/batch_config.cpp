#include "core/experiments/batch_config.hpp"

#include <sstream>
#include <vector>

#include "core/execution/json_text.hpp"
#include "core/statespace/seed_mixing.hpp"

namespace octamp::experiments {

namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

}  // namespace

std::uint64_t problem_seed(std::uint64_t batch_seed, int run, int problem) {
  // a seed below 2^53 stays exact when a spreadsheet or JSON reader turns it into a double
  using statespace::splitmix64;
  return splitmix64(splitmix64(splitmix64(batch_seed) ^ static_cast<std::uint64_t>(run)) ^ static_cast<std::uint64_t>(problem)) >> 11;
}

std::string to_json(const BatchConfig& c) {
  using execution::json_string;
  std::string o = "{\n";
  o += "  \"task\": " + json_string(c.task) + ",\n";
  o += "  \"runs\": " + std::to_string(c.runs) + ",\n";
  o += "  \"problems\": " + std::to_string(c.problems) + ",\n";
  o += "  \"seed\": " + std::to_string(c.seed) + ",\n";
  o += "  \"mode\": " + json_string(c.mode) + ",\n";
  o += "  \"max_replans\": " + std::to_string(c.max_replans) + ",\n";
  o += "  \"octamp\": " + json_string(c.version) + "\n";
  return o + "}\n";
}

std::string config_difference(const std::string& stored, const std::string& requested) {
  const auto a = lines_of(stored);
  const auto b = lines_of(requested);
  std::string diff;
  for (std::size_t i = 0; i < std::max(a.size(), b.size()); ++i) {
    const std::string x = i < a.size() ? a[i] : "";
    const std::string y = i < b.size() ? b[i] : "";
    if (x != y) diff += "  stored:" + x + "\n  asked: " + y + "\n";
  }
  return diff;
}

std::string batch_json_field(const std::string& text, const std::string& key) {
  const std::string tag = "\"" + key + "\": ";
  const auto at = text.find(tag);
  if (at == std::string::npos) return "";
  std::size_t p = at + tag.size();
  if (p < text.size() && text[p] == '"') {
    const auto end = text.find('"', p + 1);
    return end == std::string::npos ? "" : text.substr(p + 1, end - p - 1);
  }
  std::size_t e = p;
  while (e < text.size() && text[e] != ',' && text[e] != '\n' && text[e] != '}') ++e;
  return text.substr(p, e - p);
}

}  // namespace octamp::experiments
