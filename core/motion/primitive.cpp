#include "core/motion/primitive.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace octamp::motion {

std::string_view to_string(PrimitiveKind kind) { return kind == PrimitiveKind::Linear ? "linear" : "shaped"; }

PrimitiveKind classify_motion(std::span<const Pose> poses, const ClassifyOptions& options) {
  if (poses.size() < 3) return PrimitiveKind::Linear;
  const Eigen::Vector3d p0 = poses.front().position;
  const Eigen::Vector3d chord = poses.back().position - p0;
  const double length = chord.norm();
  const Eigen::Vector3d dir = length > 1e-9 ? Eigen::Vector3d(chord / length) : Eigen::Vector3d::Zero();
  const Eigen::Quaterniond& q0 = poses.front().orientation;
  const Eigen::Quaterniond& qT = poses.back().orientation;
  const double direct_angle = geometry::angle_between(q0, qT);
  if (direct_angle > options.max_linear_angle) return PrimitiveKind::Shaped;
  double best_progress = 0.0;
  for (const auto& pose : poses) {
    const Eigen::Vector3d d = pose.position - p0;
    const double progress = d.dot(dir);
    // distance to the chord segment, so going past either end also counts as leaving it
    const double along = std::clamp(progress, 0.0, length);
    if ((d - along * dir).norm() > options.path_tolerance) return PrimitiveKind::Shaped;
    if (best_progress - progress > options.backtrack_tolerance) return PrimitiveKind::Shaped;
    best_progress = std::max(best_progress, progress);
    // an orientation on the geodesic splits the direct angle exactly; any detour adds to it
    const double detour =
        geometry::angle_between(q0, pose.orientation) + geometry::angle_between(pose.orientation, qT) - direct_angle;
    if (detour > options.angle_tolerance) return PrimitiveKind::Shaped;
  }
  return PrimitiveKind::Linear;
}

MotionPrimitive MotionPrimitive::fit(std::span<const double> times, std::span<const Pose> poses,
                                     const PrimitiveFitOptions& options) {
  if (classify_motion(poses, options.classify) == PrimitiveKind::Linear) {
    LdsParameters entry = options.reach;
    entry.goal = poses.front();
    return MotionPrimitive(LinearPrimitive{Lds::fit(times, poses, options.lds), Lds(entry)});
  }
  std::vector<Eigen::Vector3d> positions;
  std::vector<Eigen::Quaterniond> orientations;
  positions.reserve(poses.size());
  orientations.reserve(poses.size());
  for (const auto& p : poses) {
    positions.push_back(p.position);
    orientations.push_back(p.orientation);
  }
  LdsParameters reach = options.reach;
  reach.goal = poses.front();
  return MotionPrimitive(ShapedPrimitive{Dmp::fit(times, positions, options.dmp, options.derivatives),
                                         QuaternionDmp::fit(times, orientations, options.dmp, options.derivatives),
                                         Lds(reach)});
}

PrimitiveKind MotionPrimitive::kind() const {
  return std::holds_alternative<LinearPrimitive>(impl_) ? PrimitiveKind::Linear : PrimitiveKind::Shaped;
}

Pose MotionPrimitive::goal() const {
  if (const auto* l = linear()) return l->lds.parameters().goal;
  const auto& s = std::get<ShapedPrimitive>(impl_);
  return Pose{s.position.demo_goal(), s.orientation.demo_goal()};
}

double MotionPrimitive::nominal_duration() const {
  if (const auto* l = linear()) return l->lds.parameters().duration;
  return std::get<ShapedPrimitive>(impl_).position.demo_duration();
}

namespace {

bool farFrom(const Pose& p, const Pose& goal, double tolerance, double angular_tolerance) {
  return (p.position - goal.position).norm() > tolerance ||
         geometry::angle_between(p.orientation, goal.orientation) > angular_tolerance;
}

/// Steps `reach` from x until within the tolerances of its goal (or max_duration), appending
/// the samples: the anti-overshoot reach of shaped primitives and the entry of linear ones.
void append_reach(const Lds& reach, double tolerance, double angular_tolerance, double max_duration, double dt, Pose& x,
                  double& t, Trajectory& out) {
  const Pose& goal = reach.parameters().goal;
  const double end = t + max_duration;
  while (farFrom(x, goal, tolerance, angular_tolerance) && t < end) {
    x = reach.step(x, dt);
    t += dt;
    out.push_back({t, x});
  }
}

Trajectory generate_shaped(const ShapedPrimitive& s, const Pose& start, double dt, double tau) {
  const std::size_t n = sample_count(dt, tau);
  Trajectory out;
  out.reserve(n);
  Pose x{start.position, start.orientation.normalized()};
  double t = 0.0;
  out.push_back({t, x});

  // linear reach to the demonstrated start, so the DMP runs with the amplitude it was fitted on
  if (s.reach_first) append_reach(s.reach, s.reach_tolerance, s.reach_angular_tolerance, s.max_reach_duration, dt, x, t, out);

  // position and orientation DMPs share one phase and one basis evaluation per step
  const Eigen::Vector3d& goal_p = s.position.demo_goal();
  const Eigen::Quaterniond& goal_q = s.orientation.demo_goal();
  Eigen::Vector3d scale = s.position.amplitude_scale(x.position, goal_p);
  // Run from wherever the hand is (no reach first), the start-to-goal drop differs from the
  // demonstrated one, and scaling the vertical forcing by its ratio scales the lift the teacher
  // made to clear what stood in the way (a bottle carried over a two-cup stack from a lower
  // start clears it by less, in proportion; a start below the goal would even turn the lift
  // into a dip). A clearance is a height over the table, not a fraction of
  // the drop: the vertical keeps the demonstrated forcing, and the spring absorbs the offsets.
  if (!s.reach_first) scale.z() = 1.0;
  DmpState ps;
  ps.y = x.position;
  QuaternionDmpState qs;
  qs.q = x.orientation;
  DmpActivations a;
  const PhaseBasis& basis = s.position.basis();
  double local = 0.0;
  for (std::size_t i = 1; i < n; ++i) {
    const double t_next = std::min(tau, static_cast<double>(i) * dt);
    const double h = t_next - local;
    basis.activations(basis.phase(local, tau), a);
    s.position.step(ps, goal_p, scale, a, tau, h);
    s.orientation.step(qs, goal_q, a, tau, h);
    local = t_next;
    out.push_back({t + local, Pose{ps.y, qs.q}});
  }
  return out;
}

Trajectory generate_linear(const LinearPrimitive& l, const Pose& start, double dt, double duration) {
  if (!l.entry_first || !l.entry ||
      !farFrom(start, l.entry->parameters().goal, l.entry_tolerance, l.entry_angular_tolerance))
    return l.lds.rollout(start, dt, duration);
  Trajectory out;
  Pose x{start.position, start.orientation.normalized()};
  double t = 0.0;
  out.push_back({t, x});
  append_reach(*l.entry, 0.002, 0.02, l.max_entry_duration, dt, x, t, out);
  const Trajectory rest = l.lds.rollout(x, dt, duration);
  for (std::size_t i = 1; i < rest.size(); ++i) out.push_back({t + rest[i].time, rest[i].pose});
  return out;
}

}  // namespace

Trajectory MotionPrimitive::generate(const Pose& start, double dt, double duration) const {
  const double d = duration > 0.0 ? duration : nominal_duration();
  if (const auto* l = linear()) return generate_linear(*l, start, dt, d);
  return generate_shaped(std::get<ShapedPrimitive>(impl_), start, dt, d);
}

Trajectory MotionPrimitive::generate_in_world(const Pose& world_start, const Pose& world_T_object, double dt,
                                              double duration) const {
  return to_world(generate(geometry::express_in(world_T_object, world_start), dt, duration), world_T_object);
}

// ---------------------------------------------------------------------------------------------
// serialisation: whitespace-separated "key value…" tokens in a fixed order, versioned by the
// first line, so that a stored primitive is readable by eye and a damaged one is named precisely

namespace {

constexpr std::string_view kMagic = "octamp-primitive";
// 2: linear primitives carry their entry reach; 1 (no entry) is still read
constexpr int kFormatVersion = 2;

class Writer {
 public:
  Writer& key(std::string_view k) {
    if (!out_.empty()) out_ += out_.back() == '\n' ? "" : " ";
    out_ += k;
    return *this;
  }
  Writer& num(double v) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    out_ += ' ';
    out_.append(buf, r.ptr);
    return *this;
  }
  Writer& word(std::string_view w) {
    out_ += ' ';
    out_ += w;
    return *this;
  }
  Writer& vec(const Eigen::Vector3d& v) { return num(v.x()).num(v.y()).num(v.z()); }
  Writer& quat(const Eigen::Quaterniond& q) { return num(q.w()).num(q.x()).num(q.y()).num(q.z()); }
  Writer& newline() {
    out_ += '\n';
    return *this;
  }
  [[nodiscard]] std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

// "'token'" or "the end of the text"; built by append to stay clear of a GCC 12 -Wrestrict false positive
void append_found(std::string& out, std::string_view t) {
  if (t.empty()) {
    out.append("the end of the text");
    return;
  }
  out.push_back('\'');
  out.append(t);
  out.push_back('\'');
}

// ASCII whitespace without std::isspace's locale lookup, which dominated parsing time
constexpr bool blank(char c) { return c == ' ' || c == '\n' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

// Longest reach a stored primitive may ask for: the slowest reach across the workspace takes
// seconds; ten minutes is beyond any motion and still finite to replay.
constexpr double kMaxReachSeconds = 600.0;

class Reader {
 public:
  explicit Reader(std::string_view text) : text_(text) {}

  // the next token, or an empty view at the end of the text
  std::string_view token() {
    while (pos_ < text_.size() && blank(text_[pos_])) ++pos_;
    const std::size_t begin = pos_;
    while (pos_ < text_.size() && !blank(text_[pos_])) ++pos_;
    ++count_;
    return text_.substr(begin, pos_ - begin);
  }
  void expect(std::string_view k) {
    const auto t = token();
    field_ = k;
    if (t != k) {
      std::string cause = "expected '";
      cause.append(k).append("', found ");
      append_found(cause, t);
      fail(cause);
    }
  }
  double num() {
    const auto t = token();
    double v = 0.0;
    const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
    if (t.empty() || r.ec != std::errc() || r.ptr != t.data() + t.size()) {
      std::string cause = "expected a number for '";
      cause.append(field_).append("', found ");
      append_found(cause, t);
      fail(cause);
    }
    return v;
  }
  /// The key `k` followed by its number.
  double number(std::string_view k) {
    expect(k);
    return num();
  }
  /// A bound on how long a reach may run: a stored 1e90 s would replay as an endless reach,
  /// so the text is refused instead.
  double reach_bound(std::string_view k) {
    const double v = number(k);
    if (!std::isfinite(v) || !(v > 0.0) || v > kMaxReachSeconds)
      fail(std::string(k) + " must be in (0, " + std::to_string(static_cast<int>(kMaxReachSeconds)) + "] s");
    return v;
  }
  Eigen::Vector3d vec() {
    const double x = num(), y = num(), z = num();
    return {x, y, z};
  }
  Eigen::Quaterniond quat() {
    const double w = num(), x = num(), y = num(), z = num();
    return Eigen::Quaterniond(w, x, y, z);
  }
  void end() {
    if (!token().empty()) fail("trailing text after the last field");
  }
  [[noreturn]] void fail(const std::string& cause) const {
    throw std::invalid_argument("motion primitive text, token " + std::to_string(count_) + ": " + cause);
  }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  int count_ = 0;
  std::string_view field_;
};

void write_lds(Writer& w, const LdsParameters& p) {
  w.key("goal").vec(p.goal.position).quat(p.goal.orientation);
  w.key("gain").num(p.gain).key("angular_gain").num(p.angular_gain);
  w.key("max_speed").num(p.max_speed).key("max_angular_speed").num(p.max_angular_speed);
  w.key("duration").num(p.duration).newline();
}

LdsParameters read_lds(Reader& r) {
  LdsParameters p;
  r.expect("goal");
  p.goal.position = r.vec();
  p.goal.orientation = r.quat();
  p.gain = r.number("gain");
  p.angular_gain = r.number("angular_gain");
  p.max_speed = r.number("max_speed");
  p.max_angular_speed = r.number("max_angular_speed");
  p.duration = r.number("duration");
  return p;
}

void write_weights(Writer& w, std::string_view key, const DmpWeights& weights) {
  w.key(key);
  for (int i = 0; i < weights.cols(); ++i) w.num(weights(0, i)).num(weights(1, i)).num(weights(2, i));
  w.newline();
}

DmpWeights read_weights(Reader& r, std::string_view key, int n) {
  r.expect(key);
  DmpWeights w(3, n);
  for (int i = 0; i < n; ++i)
    for (int d = 0; d < 3; ++d) w(d, i) = r.num();
  return w;
}

template <typename F>
auto rethrow_as_text_error(F&& f) {
  try {
    return f();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("motion primitive text: inconsistent parameters: ") + e.what());
  }
}

}  // namespace

std::string serialize(const MotionPrimitive& primitive) {
  Writer w;
  w.key(kMagic).num(kFormatVersion).word(to_string(primitive.kind())).newline();
  if (const auto* l = primitive.linear()) {
    write_lds(w, l->lds.parameters());
    w.key("entry_first").num(l->entry_first ? 1 : 0).key("entry_tolerance").num(l->entry_tolerance);
    w.key("entry_angular_tolerance").num(l->entry_angular_tolerance).key("max_entry_duration").num(l->max_entry_duration);
    w.key("entry").num(l->entry ? 1 : 0);
    if (l->entry) write_lds(w, l->entry->parameters());
    return w.take();
  }
  const ShapedPrimitive& s = *primitive.shaped();
  const DmpConfig& c = s.position.config();
  w.key("basis_count").num(c.basis_count).key("alpha_z").num(c.alpha_z).key("beta_z").num(c.beta_z);
  w.key("alpha_x").num(c.alpha_x).key("regularization").num(c.regularization);
  w.key("amplitude_epsilon").num(c.amplitude_epsilon).newline();
  w.key("duration").num(s.position.demo_duration()).newline();
  w.key("start").vec(s.position.demo_start()).quat(s.orientation.demo_start()).newline();
  w.key("goal").vec(s.position.demo_goal()).quat(s.orientation.demo_goal()).newline();
  write_weights(w, "position_weights", s.position.weights());
  write_weights(w, "orientation_weights", s.orientation.weights());
  w.key("reach_first").num(s.reach_first ? 1 : 0).key("reach_tolerance").num(s.reach_tolerance);
  w.key("reach_angular_tolerance").num(s.reach_angular_tolerance);
  w.key("max_reach_duration").num(s.max_reach_duration).newline();
  w.key("reach");
  write_lds(w, s.reach.parameters());
  return w.take();
}

MotionPrimitive deserialize_primitive(std::string_view text) {
  Reader r(text);
  r.expect(kMagic);
  const double version = r.num();
  if (version != kFormatVersion && version != 1)
    r.fail("format version " + std::to_string(version) + " is not supported (this build reads 1 and " +
           std::to_string(kFormatVersion) + ")");
  const auto kind = r.token();
  if (kind == "linear") {
    const LdsParameters p = read_lds(r);
    // format 1 has no entry: the struct's defaults, entry off
    bool entry_first = false;
    double tolerance = 0.03, angular_tolerance = 0.3, max_duration = 30.0;
    std::optional<LdsParameters> entry;
    if (version >= 2) {
      entry_first = r.number("entry_first") != 0.0;
      tolerance = r.number("entry_tolerance");
      angular_tolerance = r.number("entry_angular_tolerance");
      max_duration = r.reach_bound("max_entry_duration");
      if (r.number("entry") != 0.0) entry = read_lds(r);
    }
    r.end();
    return rethrow_as_text_error([&] {
      return MotionPrimitive(LinearPrimitive{Lds(p), entry ? std::optional<Lds>(Lds(*entry)) : std::nullopt, entry_first,
                                             tolerance, angular_tolerance, max_duration});
    });
  }
  if (kind != "shaped") r.fail("unknown primitive kind '" + std::string(kind) + "' (expected linear or shaped)");
  DmpConfig c;
  r.expect("basis_count");
  const double n = r.num();
  if (n != std::floor(n) || n < 2 || n > kMaxDmpBasis) r.fail("basis_count must be an integer in [2, 100]");
  c.basis_count = static_cast<int>(n);
  c.alpha_z = r.number("alpha_z");
  c.beta_z = r.number("beta_z");
  c.alpha_x = r.number("alpha_x");
  c.regularization = r.number("regularization");
  c.amplitude_epsilon = r.number("amplitude_epsilon");
  r.expect("duration");
  const double tau = r.num();
  r.expect("start");
  const Eigen::Vector3d sp = r.vec();
  const Eigen::Quaterniond sq = r.quat();
  r.expect("goal");
  const Eigen::Vector3d gp = r.vec();
  const Eigen::Quaterniond gq = r.quat();
  DmpWeights wp = read_weights(r, "position_weights", c.basis_count);
  DmpWeights wq = read_weights(r, "orientation_weights", c.basis_count);
  r.expect("reach_first");
  const bool reach_first = r.num() != 0.0;
  r.expect("reach_tolerance");
  const double reach_tol = r.num();
  r.expect("reach_angular_tolerance");
  const double reach_ang = r.num();
  const double max_reach = r.reach_bound("max_reach_duration");
  r.expect("reach");
  const LdsParameters reach = read_lds(r);
  r.end();
  return rethrow_as_text_error([&] {
    return MotionPrimitive(ShapedPrimitive{Dmp(c, sp, gp, tau, std::move(wp)), QuaternionDmp(c, sq, gq, tau, std::move(wq)),
                                           Lds(reach), reach_first, reach_tol, reach_ang, max_reach});
  });
}

}  // namespace octamp::motion
