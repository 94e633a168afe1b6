// libFuzzer target: the text form of a motion primitive as the schema database stores it. A
// primitive read back must generate a trajectory; a bad text is an invalid_argument naming the
// field.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string_view>

#include "core/motion/primitive.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace octamp;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const motion::MotionPrimitive p = motion::deserialize_primitive(text);
    // what was accepted is usable: a short trajectory from its own goal, bounded in length
    const double duration = std::min(p.nominal_duration(), 2.0);
    if (std::isfinite(duration) && duration > 0.0) (void)p.generate(p.goal(), 0.01, duration);
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
