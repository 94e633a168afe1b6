// The typed settings of a run (experiments/batch/run_settings.hpp): one description per field
// gives the parser, the checks, --help and what batch.json records.
#include <gtest/gtest.h>

#include <map>
#include <stdexcept>
#include <string>

#include "experiments/batch/run_settings.hpp"

namespace {

using namespace octamp;
using experiments::Setting;

std::string error_of(const std::vector<std::string>& texts) {
  try {
    (void)experiments::parse_settings(texts);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(RunSettings, SwitchesAndChoicesAreTypedAndNumbersRangeChecked) {
  const auto s = experiments::parse_settings({"loop.avoid_refused=off", "loop.return_to_rest=shoulder_bent_back",
                                              "segmentation.radius=0.25", "player.demonstration_frame=0"});
  // sorted by key, each value in its type's canonical form
  ASSERT_EQ(s.size(), 4u);
  EXPECT_EQ(s[0], (Setting{"loop.avoid_refused", false}));
  EXPECT_EQ(s[1], (Setting{"loop.return_to_rest", std::string("shoulder_bent_back")}));
  EXPECT_EQ(s[2], (Setting{"player.demonstration_frame", false}));
  EXPECT_EQ(s[3], (Setting{"segmentation.radius", 0.25}));
  const experiments::RunSettings r = experiments::run_settings(s, "sa", 5);
  EXPECT_FALSE(r.loop.avoid_refused);
  EXPECT_EQ(r.loop.return_to_rest, sim::Robot::RestReturn::ShoulderBentBack);
  EXPECT_FALSE(r.loop.player.demonstration_frame);
  EXPECT_EQ(r.loop.segmenter.radius, 0.25);
  EXPECT_EQ(r.loop.mode, schema::KeyKind::SingleAction);
  EXPECT_EQ(r.loop.max_replans, 5);
  // what is not set keeps its default
  EXPECT_TRUE(r.loop.redemonstrate_failed);
  EXPECT_EQ(r.loop.settle_time, sim::LoopConfig{}.settle_time);
  // a choice's position is accepted as sweeps write numbers, and stored by name
  EXPECT_EQ(experiments::parse_settings({"loop.return_to_rest=0"})[0].value, experiments::SettingValue(std::string("never")));
  // batch.json's typed values come back as they went
  EXPECT_EQ(experiments::checked_settings(s), s);
}

TEST(RunSettings, WrongValuesNameTheKeyAndWhatItTakes) {
  EXPECT_NE(error_of({"segmentation.radius=0.3m"}).find("segmentation.radius=0.3m: not a finite number"), std::string::npos);
  EXPECT_NE(error_of({"segmentation.radius=nan"}).find("not a finite number"), std::string::npos);
  EXPECT_NE(error_of({"segmentation.radius=inf"}).find("not a finite number"), std::string::npos);
  EXPECT_NE(error_of({"segmentation.radius=2"}).find("out of range [0.05, 1] m"), std::string::npos);
  EXPECT_NE(error_of({"loop.ask_when_struck=2"}).find("a switch takes true or false"), std::string::npos);
  EXPECT_NE(error_of({"loop.return_to_rest=sometimes"}).find("takes one of never, shoulder_bent_back, off_rest_branch, always"),
            std::string::npos);
  EXPECT_NE(error_of({"loop.return_to_rest=4"}).find("takes one of"), std::string::npos);
  EXPECT_NE(error_of({"colour=red"}).find("unknown parameter 'colour'; known: segmentation.radius"), std::string::npos);
  EXPECT_NE(error_of({"loop.settle_time=1", "loop.settle_time=2"}).find("loop.settle_time is given twice"), std::string::npos);
  // the removed switch is unknown now, not silently ignored
  EXPECT_NE(error_of({"loop.ask_when_unreachable=1"}).find("unknown parameter"), std::string::npos);
}

TEST(RunSettings, HelpListsEverySettingWithItsDefault) {
  const std::string help = experiments::setting_help();
  EXPECT_NE(help.find("  segmentation.radius = 0.2 m in [0.05, 1]: "), std::string::npos) << help;
  EXPECT_NE(help.find("  loop.ask_when_struck = true (true|false): "), std::string::npos) << help;
  EXPECT_NE(help.find("  loop.return_to_rest = always (never|shoulder_bent_back|off_rest_branch|always): "), std::string::npos)
      << help;
}

// Reads every setting's value, by key, as text.
class Reader final : public experiments::SettingVisitor {
 public:
  std::map<std::string, std::string> values;
  std::map<std::string, std::string> other;  // a value of each setting that is not its default
  void number(const experiments::SettingInfo& info, double& v) override {
    values[info.key] = std::to_string(v);
    other[info.key] = experiments::to_string(experiments::SettingValue(v == info.max ? info.min : info.max));
  }
  void flag(const experiments::SettingInfo& info, bool& v) override {
    values[info.key] = v ? "true" : "false";
    other[info.key] = v ? "false" : "true";
  }
  void choice(const experiments::SettingInfo& info, const std::vector<std::string>& names, int& v) override {
    values[info.key] = names[static_cast<std::size_t>(v)];
    other[info.key] = names[static_cast<std::size_t>(v) == 0 ? 1 : 0];
  }
};

// every described setting reaches a field of its own: set to another value, that one field
// changes and no other
TEST(RunSettings, EverySettingReachesItsOwnField) {
  experiments::RunSettings defaults;
  Reader base;
  experiments::visit_settings(defaults, base);
  ASSERT_GE(base.values.size(), 25u);
  for (const auto& [key, value] : base.other) {
    experiments::RunSettings changed = experiments::run_settings(experiments::parse_settings({key + "=" + value}));
    Reader after;
    experiments::visit_settings(changed, after);
    for (const auto& [k, v] : after.values) {
      if (k == key) EXPECT_NE(v, base.values[k]) << key << "=" << value << " left its field as it was";
      else EXPECT_EQ(v, base.values[k]) << key << "=" << value << " changed " << k;
    }
  }
}

}  // namespace
