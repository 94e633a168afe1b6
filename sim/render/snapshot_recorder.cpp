#include "sim/render/snapshot_recorder.hpp"

#include <cstdio>
#include <filesystem>

namespace octamp::sim {

SnapshotRecorder::SnapshotRecorder(OffscreenRenderer& renderer, SnapshotOptions options)
    : renderer_(&renderer), options_(std::move(options)) {}

void SnapshotRecorder::record_sequence(FrameSequenceOptions options) {
  sequence_ = std::make_unique<FrameSequenceRecorder>(*renderer_, std::move(options));
}

void SnapshotRecorder::after_step(const mjData& data) {
  if (sequence_) sequence_->observe(data);
}

void SnapshotRecorder::after_action(const mjData& data, std::string_view caption) {
  snapshot(data, std::string(caption));
}

void SnapshotRecorder::snapshot(const mjData& data, std::string caption) {
  Image frame = renderer_->render(data, options_.camera, options_.settings);
  if (!options_.directory.empty()) {
    char name[32];
    std::snprintf(name, sizeof name, "snapshot_%03zu.png", snapshots_.size());
    write_png(frame, (std::filesystem::path(options_.directory) / name).string());
  }
  snapshots_.push_back({std::move(frame), std::move(caption)});
}

Image SnapshotRecorder::contact_sheet(const ContactSheetLayout& layout) {
  return compose_contact_sheet(snapshots_, layout, *renderer_);
}

void SnapshotRecorder::write_contact_sheet(const std::string& path, const ContactSheetLayout& layout) {
  write_png(contact_sheet(layout), path);
}

}  // namespace octamp::sim
