#include "core/experiments/batch_config.hpp"

#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <tuple>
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

Setting parse_setting(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw std::invalid_argument("'" + text + "' is not key=value");
  Setting s{text.substr(0, eq), 0.0};
  const std::string value = text.substr(eq + 1);
  if (!parse_whole(value, s.value) || !std::isfinite(s.value))
    throw std::invalid_argument("'" + text + "': the value '" + value + "' is not a finite number");
  return s;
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
  BatchConfig c;
  c.task.clear();
  const auto lines = lines_of(text);
  const auto bad = [&](std::size_t i, const std::string& why) {
    return std::invalid_argument(file + ":" + std::to_string(i + 1) + ": " + why);
  };
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    if (l == "{" || l == "}") continue;
    const auto colon = l.find("\": ");
    if (l.rfind("  \"", 0) != 0 || colon == std::string::npos) throw bad(i, "not a line of a batch.json");
    const std::string key = l.substr(3, colon - 3);
    std::string value = l.substr(colon + 3);
    if (!value.empty() && value.back() == ',') value.pop_back();
    const bool quoted = value.size() >= 2 && value.front() == '"' && value.back() == '"';
    const std::string str = quoted ? value.substr(1, value.size() - 2) : value;
    bool ok = true;
    if (key == "task") c.task = str;
    else if (key == "runs") ok = parse_whole(value, c.runs);
    else if (key == "problems") ok = parse_whole(value, c.problems);
    else if (key == "seed") ok = parse_whole(value, c.seed);
    else if (key == "mode") c.mode = str;
    else if (key == "max_replans") ok = parse_whole(value, c.max_replans);
    else if (key == "octamp") c.version = str;
    else if (key == "scenario") c.scenario = str;
    else if (key.rfind("set ", 0) == 0) {
      try {
        c.settings.push_back(parse_setting(key.substr(4) + "=" + value));
      } catch (const std::invalid_argument& e) {
        throw bad(i, e.what());
      }
    } else if (key == "shard") {
      try {
        std::tie(c.shard, c.shards) = parse_shard(str);
      } catch (const std::invalid_argument& e) {
        throw bad(i, e.what());
      }
    } else {
      throw bad(i, "unknown key '" + key + "'");
    }
    if (!ok) throw bad(i, "'" + value + "' is not a whole number for " + key);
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

std::string to_json(const BatchConfig& c) {
  using execution::json_string;
  std::string o = "{\n";
  o += "  \"task\": " + json_string(c.task) + ",\n";
  o += "  \"runs\": " + std::to_string(c.runs) + ",\n";
  o += "  \"problems\": " + std::to_string(c.problems) + ",\n";
  o += "  \"seed\": " + std::to_string(c.seed) + ",\n";
  o += "  \"mode\": " + json_string(c.mode) + ",\n";
  o += "  \"max_replans\": " + std::to_string(c.max_replans) + ",\n";
  if (!c.scenario.empty()) o += "  \"scenario\": " + json_string(c.scenario) + ",\n";
  for (const Setting& set : c.settings) o += "  \"set " + set.key + "\": " + number_text(set.value) + ",\n";
  if (c.shards > 1) o += "  \"shard\": \"" + std::to_string(c.shard) + "/" + std::to_string(c.shards) + "\",\n";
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
