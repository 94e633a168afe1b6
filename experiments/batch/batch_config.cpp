#include "experiments/batch/batch_config.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <type_traits>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiments/batch/batch_config_json.hpp"

#include "core/statespace/seed_mixing.hpp"

namespace octamp::experiments {

namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

// the whole of `text` as a number of type T (no sign or space tolerated beyond from_chars')
template <typename T>
bool parse_whole(const std::string& text, T& out) {
  const auto r = std::from_chars(text.data(), text.data() + text.size(), out);
  return !text.empty() && r.ec == std::errc() && r.ptr == text.data() + text.size();
}

// the shortest text that reads back as the same double
std::string number_text(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace

std::string to_string(const SettingValue& value) {
  if (const double* d = std::get_if<double>(&value)) return number_text(*d);
  if (const bool* b = std::get_if<bool>(&value)) return *b ? "true" : "false";
  return std::get<std::string>(value);
}

Setting parse_setting(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw std::invalid_argument("'" + text + "' is not key=value");
  return {text.substr(0, eq), text.substr(eq + 1)};
}

std::pair<int, int> parse_shard(const std::string& text) {
  int i = -1, n = -1;
  const auto slash = text.find('/');
  if (slash == std::string::npos || !parse_whole(text.substr(0, slash), i) || !parse_whole(text.substr(slash + 1), n) || n < 1 ||
      i < 0 || i >= n)
    throw std::invalid_argument("'" + text + "' is not I/N with 0 <= I < N (e.g. 0/4 … 3/4)");
  return {i, n};
}

BatchConfig read_batch_json(const std::string& text, const std::string& file) {
  const auto line_of = [&](std::size_t byte) {
    return 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(std::min(byte, text.size())), '\n');
  };
  // the line a key stands on, for messages about its value
  const auto key_line = [&](const std::string& key) {
    const auto at = text.find(nlohmann::json(key).dump() + ":");
    return at == std::string::npos ? 0 : line_of(at);
  };
  const auto bad = [&](long line, const std::string& why) {
    return std::invalid_argument(file + ":" + std::to_string(line) + ": " + why);
  };
  nlohmann::ordered_json j;
  try {
    j = nlohmann::ordered_json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw bad(line_of(e.byte == 0 ? 0 : e.byte - 1), std::string("not JSON: ") + e.what());
  }
  if (!j.is_object()) throw bad(1, "not a JSON object");
  BatchConfig c;
  c.task.clear();
  for (const auto& item : j.items()) {
    // named, not structured bindings: the lambdas below capture them
    const std::string key = item.key();
    const nlohmann::ordered_json& value = item.value();
    const long line = key_line(key);
    const auto whole = [&](auto& out) {
      if (!value.is_number_integer()) throw bad(line, "'" + value.dump() + "' is not a whole number for " + key);
      out = value.get<std::remove_reference_t<decltype(out)>>();
    };
    const auto text_of = [&]() {
      if (!value.is_string()) throw bad(line, "'" + value.dump() + "' is not a string for " + key);
      return value.get<std::string>();
    };
    if (key == "task") c.task = text_of();
    else if (key == "runs") whole(c.runs);
    else if (key == "problems") whole(c.problems);
    else if (key == "seed") whole(c.seed);
    else if (key == "mode") c.mode = text_of();
    else if (key == "max_replans") whole(c.max_replans);
    else if (key == "octamp") c.version = text_of();
    else if (key == "scenario") c.scenario = text_of();
    else if (key.rfind("set ", 0) == 0) {
      Setting s{key.substr(4), 0.0};
      if (value.is_boolean()) s.value = value.get<bool>();
      else if (value.is_number()) s.value = value.get<double>();
      else if (value.is_string()) s.value = value.get<std::string>();
      else throw bad(line, "'" + value.dump() + "' is no setting's value for " + key);
      c.settings.push_back(std::move(s));
    } else if (key == "shard") {
      try {
        std::tie(c.shard, c.shards) = parse_shard(text_of());
      } catch (const std::invalid_argument& e) {
        throw bad(line, e.what());
      }
    } else {
      throw bad(line, "unknown key '" + key + "'");
    }
  }
  if (c.task.empty() || to_json(c) != text)
    throw std::invalid_argument(file + ": not a batch.json as this octamp writes it (edited by hand, or another version's)");
  return c;
}

std::string without_shard(const std::string& batch_json) {
  std::string out;
  for (const auto& l : lines_of(batch_json))
    if (l.find("\"shard\": ") == std::string::npos) out += l + "\n";
  return out;
}

std::uint64_t problem_seed(std::uint64_t batch_seed, int run, int problem) {
  // a seed below 2^53 stays exact when a spreadsheet or JSON reader turns it into a double
  using statespace::splitmix64;
  return splitmix64(splitmix64(splitmix64(batch_seed) ^ static_cast<std::uint64_t>(run)) ^ static_cast<std::uint64_t>(problem)) >> 11;
}

nlohmann::ordered_json config_object(const BatchConfig& c) {
  nlohmann::ordered_json j;
  j["task"] = c.task;
  j["runs"] = c.runs;
  j["problems"] = c.problems;
  j["seed"] = c.seed;
  j["mode"] = c.mode;
  j["max_replans"] = c.max_replans;
  if (!c.scenario.empty()) j["scenario"] = c.scenario;
  for (const Setting& set : c.settings)
    std::visit([&](const auto& v) { j["set " + set.key] = v; }, set.value);
  if (c.shards > 1) j["shard"] = std::to_string(c.shard) + "/" + std::to_string(c.shards);
  j["octamp"] = c.version;
  return j;
}

std::string to_json(const BatchConfig& c) { return config_object(c).dump(2) + "\n"; }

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
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (!j.is_object() || !j.contains(key)) return "";
  const nlohmann::json& v = j[key];
  return v.is_string() ? v.get<std::string>() : v.dump();
}

}  // namespace octamp::experiments
