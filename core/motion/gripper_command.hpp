#pragma once
// The gripper command a teacher gives, or a schema leaf issues when its motion ends.

#include <stdexcept>
#include <string>
#include <string_view>

namespace octamp::motion {

/// Open/close command; None means "leave the gripper as it is".
enum class GripperCommand { None, Open, Close };

[[nodiscard]] inline std::string_view to_string(GripperCommand c) {
  switch (c) {
    case GripperCommand::Open: return "open";
    case GripperCommand::Close: return "close";
    case GripperCommand::None: break;
  }
  return "none";
}

/// @throws std::invalid_argument for anything but "none", "open", "close".
[[nodiscard]] inline GripperCommand parse_gripper_command(std::string_view text) {
  if (text == "none") return GripperCommand::None;
  if (text == "open") return GripperCommand::Open;
  if (text == "close") return GripperCommand::Close;
  throw std::invalid_argument("unknown gripper command '" + std::string(text) + "' (expected none, open or close)");
}

}  // namespace octamp::motion
