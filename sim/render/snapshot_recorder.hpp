#pragma once
// The rendering hooks an executor calls while it runs a plan: per-action snapshots (for contact
// sheets like the paper's Fig. 5) and per-step frame sequences. An executor holds an
// ExecutionObserver pointer, which is null when nothing renders, so plain runs pay nothing.

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "sim/render/contact_sheet.hpp"
#include "sim/render/frame_sequence.hpp"
#include "sim/render/offscreen_renderer.hpp"

namespace octamp::sim {

/// What an executor reports while it runs. Observers only read the state they are given; the
/// default implementations do nothing, so an observer overrides what it needs.
class ExecutionObserver {
 public:
  virtual ~ExecutionObserver() = default;
  /// After every physics step of an execution.
  virtual void after_step(const mjData& data) { (void)data; }
  /// After a symbolic action ended (reached its post-condition or failed), with a caption such
  /// as "pick-top whiteB blueB" or "place-on greenB tablem (failed: lost grasp)".
  virtual void after_action(const mjData& data, std::string_view caption) {
    (void)data;
    (void)caption;
  }
};

/// What a SnapshotRecorder shoots.
struct SnapshotOptions {
  CameraChoice camera = NamedCamera{"front"};
  FrameSettings settings{.width = 480, .height = 360};
  std::string directory{};  ///< when not empty, each snapshot is also written as snapshot_NNN.png
};

/// An ExecutionObserver that keeps one frame per executed action (and any extra snapshot()),
/// with its caption, and composes them into a contact sheet. Optionally also records a frame
/// sequence from after_step. Keeps a reference to the renderer.
class SnapshotRecorder final : public ExecutionObserver {
 public:
  SnapshotRecorder(OffscreenRenderer& renderer, SnapshotOptions options = {});

  /// Also write a frame sequence during steps. @throws RenderError as FrameSequenceRecorder does.
  void record_sequence(FrameSequenceOptions options);

  void after_step(const mjData& data) override;
  void after_action(const mjData& data, std::string_view caption) override;

  /// Takes a snapshot outside an action, e.g. the settled initial state ("initial state").
  void snapshot(const mjData& data, std::string caption);

  [[nodiscard]] const std::vector<SheetFrame>& snapshots() const { return snapshots_; }
  /// The recorded sequence, or null when record_sequence was not called.
  [[nodiscard]] const FrameSequenceRecorder* sequence() const { return sequence_.get(); }

  /// All snapshots so far as one sheet. @throws RenderError when there are none.
  [[nodiscard]] Image contact_sheet(const ContactSheetLayout& layout = {});
  void write_contact_sheet(const std::string& path, const ContactSheetLayout& layout = {});

 private:
  OffscreenRenderer* renderer_ = nullptr;
  SnapshotOptions options_;
  std::vector<SheetFrame> snapshots_;
  std::unique_ptr<FrameSequenceRecorder> sequence_;
};

}  // namespace octamp::sim
