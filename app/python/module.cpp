// _octamp: the C++ side of the Python package `octamp` (app/python/octamp). The package's calls
// run the command line in this process (app/command_line.hpp), so they take the same options,
// print the same messages and end with the same exit codes as `octamp`; the settled scene and
// its renderer, and a keying written in Python, are bound directly.
#include <pthread.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <csignal>
#include <cstring>
#include <iostream>
#include <memory>
#include <optional>
#include <streambuf>
#include <string>
#include <utility>
#include <vector>

#include "app/command_line.hpp"
#include "core/execution/keyings.hpp"
#include "core/installation/build_version.hpp"
#include "core/installation/data_location.hpp"
#include "core/installation/interruption.hpp"
#include "core/scenario/scenario_spec.hpp"
#include "core/statespace/initial_states.hpp"
#include "sim/render/offscreen_renderer.hpp"
#include "sim/render/render_error.hpp"
#include "sim/scenario/scenario_realiser.hpp"
#include "sim/scenario/task_scene.hpp"
#include "sim/world/error.hpp"
#include "sim/world/world.hpp"

namespace py = pybind11;

namespace octamp::python {

namespace {

pthread_t main_thread;

// Python's SIGINT handler only sets a flag the interpreter reads between bytecodes, which it
// does not run while C++ works without the GIL: for that time Ctrl-C asks the work to stop
// (installation::request_interrupt), and the call then raises KeyboardInterrupt.
class SigintAsInterrupt {
 public:
  SigintAsInterrupt() {
    installation::clear_interrupt();
    // signal handlers are the process's, and Python keeps SIGINT for its main thread
    if (!pthread_equal(pthread_self(), main_thread)) return;
    struct sigaction action {};
    action.sa_handler = [](int) { installation::request_interrupt(); };
    sigemptyset(&action.sa_mask);
    installed_ = ::sigaction(SIGINT, &action, &previous_) == 0;
  }
  ~SigintAsInterrupt() {
    if (installed_) ::sigaction(SIGINT, &previous_, nullptr);
  }
  SigintAsInterrupt(const SigintAsInterrupt&) = delete;
  SigintAsInterrupt& operator=(const SigintAsInterrupt&) = delete;

 private:
  struct sigaction previous_ {};
  bool installed_ = false;
};

// Keeps what a C++ stream is given, and passes it on to the stream's own buffer when echoing
// (a batch's progress on the terminal).
class TeeBuffer : public std::streambuf {
 public:
  explicit TeeBuffer(std::streambuf* echo) : echo_(echo) {}
  [[nodiscard]] const std::string& text() const { return text_; }

 protected:
  int_type overflow(int_type c) override {
    if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
    const char ch = traits_type::to_char_type(c);
    text_.push_back(ch);
    if (echo_ != nullptr) echo_->sputc(ch);
    return c;
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    text_.append(s, static_cast<std::size_t>(n));
    if (echo_ != nullptr) echo_->sputn(s, n);
    return n;
  }
  int sync() override { return echo_ != nullptr ? echo_->pubsync() : 0; }

 private:
  std::streambuf* echo_;
  std::string text_;
};

// A C++ stream captured for the length of a call.
class CapturedStream {
 public:
  CapturedStream(std::ostream& stream, bool echo) : stream_(&stream), previous_(stream.rdbuf()), tee_(echo ? previous_ : nullptr) {
    stream.flush();
    stream.rdbuf(&tee_);
  }
  ~CapturedStream() {
    stream_->flush();
    stream_->rdbuf(previous_);
  }
  CapturedStream(const CapturedStream&) = delete;
  CapturedStream& operator=(const CapturedStream&) = delete;
  [[nodiscard]] const std::string& text() const { return tee_.text(); }

 private:
  std::ostream* stream_;
  std::streambuf* previous_;
  TeeBuffer tee_;
};

// A Python exception raised inside a keying hook travels through the C++ loop as this (no
// std::exception, so no handler there turns it into a failed action), and is raised again.
class HookFailed final {};

// The Python callable of a keying, kept alive and released only with the GIL held.
struct PythonKeying {
  py::object function;
  std::optional<py::error_already_set> error;
  ~PythonKeying() {
    py::gil_scoped_acquire gil;
    error.reset();
    function = py::object();
  }
};

/// What a keying hook is given for one plan step.
struct KeyStep {
  std::vector<std::string> plan;
  std::size_t t = 0;
  schema::ObjectAbstraction abstraction;
  std::vector<std::string> facts;

  [[nodiscard]] std::string at(std::ptrdiff_t i) const {
    return i < 0 || i >= static_cast<std::ptrdiff_t>(plan.size()) ? std::string() : plan[static_cast<std::size_t>(i)];
  }
  [[nodiscard]] std::string abstract(const std::string& action) const {
    return schema::abstract(schema::SymbolicAction::parse(action), abstraction).str();
  }
};

schema::SymbolicAction action_of(const py::handle& h, const char* what) {
  if (h.is_none()) return {};
  if (!py::isinstance<py::str>(h)) throw py::type_error(std::string("a keying's ") + what + " must be a str, got " + std::string(py::str(h.get_type())));
  try {
    return schema::SymbolicAction::parse(h.cast<std::string>());
  } catch (const std::invalid_argument& e) {
    throw py::value_error(std::string("a keying's ") + what + ": " + e.what());
  }
}

// str: the action alone (the SA form); (pre, now, post): a context.
schema::ActionContextKey key_of(const py::object& result) {
  if (py::isinstance<py::str>(result)) return schema::ActionContextKey::single_action(action_of(result, "key"));
  if (py::isinstance<py::tuple>(result) || py::isinstance<py::list>(result)) {
    const py::sequence s = result.cast<py::sequence>();
    if (s.size() == 3) return {action_of(s[0], "pre"), action_of(s[1], "now"), action_of(s[2], "post"), schema::KeyKind::Context, {}, {}};
  }
  throw py::type_error("a keying returns a str (the action alone) or a (pre, now, post) tuple of str, got " +
                       std::string(py::str(result.get_type())));
}

execution::CustomKeying keying_of(const std::string& name, const std::shared_ptr<PythonKeying>& hook) {
  return {name, [hook](const execution::KeyRequest& r) {
            py::gil_scoped_acquire gil;
            try {
              KeyStep step;
              for (const auto& a : r.plan) step.plan.push_back(a.str());
              step.t = r.t;
              step.abstraction = *r.abstraction;
              step.facts.assign(r.facts.begin(), r.facts.end());
              return key_of(hook->function(step));
            } catch (py::error_already_set& e) {
              hook->error.emplace(std::move(e));
            } catch (const py::builtin_exception& e) {
              e.set_error();
              hook->error.emplace();
            }
            throw HookFailed{};
          },
          {}};
}

// Runs `octamp ARGS…`; returns (exit code, stdout, stderr).
py::tuple command(const std::vector<std::string>& args, const py::object& keying, const std::string& keying_name, bool echo) {
  app::CommandHooks hooks;
  std::shared_ptr<PythonKeying> hook;
  if (!keying.is_none()) {
    if (!PyCallable_Check(keying.ptr())) throw py::type_error("keying must be a callable");
    if (execution::is_builtin_keying(keying_name))
      throw py::value_error("keying_name '" + keying_name + "' is a built-in keying's; give the keying a name of its own");
    hook = std::make_shared<PythonKeying>();
    hook->function = keying;
    hooks.keying = keying_of(keying_name, hook);
  }
  std::vector<std::string> words{"octamp"};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  int code = kInternalError;
  bool interrupted = false, hook_failed = false;
  std::string out, err;
  {
    py::gil_scoped_release release;
    SigintAsInterrupt sigint;
    CapturedStream captured_out(std::cout, echo);
    CapturedStream captured_err(std::cerr, echo);
    try {
      code = app::run_command_line(static_cast<int>(words.size()), argv.data(), hooks);
    } catch (const installation::Interrupted&) {
      interrupted = true;
    } catch (const HookFailed&) {
      hook_failed = true;
    }
    interrupted = interrupted || installation::interrupt_requested();
    installation::clear_interrupt();
    std::cout.flush();
    std::cerr.flush();
    out = captured_out.text();
    err = captured_err.text();
  }
  if (hook_failed && hook->error) {
    py::error_already_set e = std::move(*hook->error);
    hook->error.reset();
    e.restore();
    throw py::error_already_set();
  }
  if (interrupted) {
    PyErr_SetNone(PyExc_KeyboardInterrupt);
    throw py::error_already_set();
  }
  return py::make_tuple(code, out, err);
}

/// A task's seeded random initial state, realised in MuJoCo and settled.
class Scene {
 public:
  Scene(const std::optional<std::string>& task, const std::optional<std::string>& scenario, std::uint64_t seed) : seed_(seed) {
    if (task.has_value() == scenario.has_value()) throw UsageError("octamp.Scene: give task or scenario (one of them)");
    py::gil_scoped_release release;
    SigintAsInterrupt sigint;
    const std::filesystem::path data = installation::data_dir();
    scene_ = std::make_unique<sim::TaskScene>(task ? scenario::load_task_scenario(*task, data) : scenario::load_scenario(*scenario, data));
    world_.emplace(scene_->model());
    realised_ = sim::ScenarioRealiser(*scene_).realise(*world_, statespace::draw_state(scene_->spec().initial_states, seed), seed);
  }

  [[nodiscard]] const std::string& task() const { return scene_->spec().task; }
  [[nodiscard]] std::uint64_t seed() const { return seed_; }
  [[nodiscard]] const std::vector<std::string>& facts() const { return realised_.observed; }
  [[nodiscard]] const std::vector<std::string>& intended() const { return realised_.intended; }
  [[nodiscard]] bool matches() const { return realised_.matches(); }
  [[nodiscard]] double settled_time() const { return realised_.settled_time; }
  [[nodiscard]] std::vector<std::string> objects() const {
    std::vector<std::string> names;
    for (const auto& o : scene_->spec().objects) names.push_back(o.name);
    return names;
  }
  [[nodiscard]] std::string problem() const {
    return scenario::problem_text(scene_->spec(), realised_.observed, task() + "-seed" + std::to_string(seed_));
  }
  /// name -> (x, y, z, qw, qx, qy, qz) of each object's body frame, metres.
  [[nodiscard]] py::dict poses() const {
    py::dict out;
    for (const auto& o : scene_->spec().objects) {
      const auto p = world_->bodyPose(scene_->objectBody(o.name));
      out[py::str(o.name)] = py::make_tuple(p.position.x(), p.position.y(), p.position.z(), p.orientation.w(), p.orientation.x(),
                                            p.orientation.y(), p.orientation.z());
    }
    return out;
  }

  py::array_t<std::uint8_t> render(int width, int height, const std::string& camera, bool shadows) {
    if (width <= 0 || height <= 0 || width > 4096 || height > 4096)
      throw UsageError("octamp.Scene.render: width and height are 1 … 4096 pixels");
    if (scene_->model().findId(mjOBJ_CAMERA, camera) < 0)
      throw UsageError("octamp.Scene.render: the " + task() + " scene has no camera '" + camera + "'");
    sim::Image image;
    {
      py::gil_scoped_release release;
      if (!renderer_ || renderer_size_ != std::pair{std::max(width, 640), std::max(height, 480)}) {
        renderer_size_ = {std::max(width, 640), std::max(height, 480)};
        sim::RendererOptions options;
        options.max_width = renderer_size_.first;
        options.max_height = renderer_size_.second;
        renderer_.reset();
        renderer_ = std::make_unique<sim::OffscreenRenderer>(*scene_->model().raw(), options);
      }
      sim::FrameSettings settings;
      settings.width = width;
      settings.height = height;
      settings.shadows = shadows;
      image = renderer_->render(*world_->raw(), sim::NamedCamera{camera}, settings);
    }
    py::array_t<std::uint8_t> pixels({image.height(), image.width(), 3});
    std::memcpy(pixels.mutable_data(), image.bytes().data(), image.bytes().size());
    return pixels;
  }

 private:
  std::uint64_t seed_;
  std::unique_ptr<sim::TaskScene> scene_;
  std::optional<sim::World> world_;
  sim::RealisedState realised_;
  std::unique_ptr<sim::OffscreenRenderer> renderer_;
  std::pair<int, int> renderer_size_{0, 0};
};

// The exception classes of octamp.errors, raised for the C++ errors of direct calls (Scene).
void register_errors(const py::module_& errors) {
  static py::object bad_input = errors.attr("BadInput");
  static py::object usage = errors.attr("UsageError");
  static py::object diverged = errors.attr("SimulationDiverged");
  static py::object output = errors.attr("OutputError");
  py::register_exception_translator([](std::exception_ptr p) {
    auto raise = [](const py::object& type, const std::string& message, int code) {
      PyErr_SetObject(type.ptr(), py::make_tuple(message, code).ptr());
    };
    try {
      if (p) std::rethrow_exception(p);
    } catch (const installation::Interrupted&) {
      PyErr_SetNone(PyExc_KeyboardInterrupt);
    } catch (const UsageError& e) {
      raise(usage, e.what(), kUsageError);
    } catch (const scenario::ScenarioError& e) {
      raise(bad_input, e.what(), kBadInput);
    } catch (const installation::DataNotFound& e) {
      raise(bad_input, e.what(), kBadInput);
    } catch (const sim::DivergenceError& e) {
      raise(diverged, e.what(), kSimulationFailure);
    } catch (const sim::RenderError& e) {
      raise(output, e.what(), kOutputError);
    }
  });
}

}  // namespace

}  // namespace octamp::python

PYBIND11_MODULE(_octamp, m) {
  using namespace octamp;
  using namespace octamp::python;
  main_thread = pthread_self();
  m.doc() = "The C++ side of the octamp package; use the functions of `octamp` itself.";
  register_errors(py::module_::import("octamp.errors"));

  m.def("command", &command, py::arg("args"), py::arg("keying") = py::none(), py::arg("keying_name") = "",
        py::arg("echo") = false,
        "Runs `octamp ARGS…` in this process; returns (exit code, stdout, stderr). `keying`, a callable, keys the "
        "schemata of `--mode KEYING_NAME`.");
  m.def("set_data_dir", [](const std::string& dir) { installation::set_data_dir(dir); }, py::arg("dir"),
        "Reads models/ and scenarios/ from DIR, as `octamp --data-dir DIR` (an empty string clears it).");
  m.def("data_dir", [] {
    const auto l = installation::locate_data();
    return py::make_tuple(l.root.string(), l.found_by);
  }, "(folder, how it was found) of the data octamp reads.");
  m.def("version", [] { return installation::project_version(); });
  m.def("commit", [] { return installation::git_commit(); });

  m.def(
      "builtin_keyings",
      [] {
        std::vector<std::pair<std::string, std::string>> out;
        for (const auto& k : execution::builtin_keyings()) out.emplace_back(k.name, k.looks_at);
        return out;
      },
      "the built-in keyings: (name, what its key is made of)");
  m.def("is_builtin_keying", &execution::is_builtin_keying, py::arg("name"), "whether NAME is a built-in keying's");
  py::class_<KeyStep>(m, "KeyStep", "One plan step, as a keying hook is given it.")
      .def_readonly("plan", &KeyStep::plan, "the plan's grounded actions, e.g. 'pick-top whiteb blueb'")
      .def_readonly("t", &KeyStep::t, "the step's index in plan")
      .def_readonly("facts", &KeyStep::facts, "the facts believed as the step begins, e.g. '(on tablel bottle)'")
      .def_property_readonly("action", [](const KeyStep& s) { return s.at(static_cast<std::ptrdiff_t>(s.t)); }, "plan[t]")
      .def_property_readonly("previous", [](const KeyStep& s) { return s.at(static_cast<std::ptrdiff_t>(s.t) - 1); },
                             "plan[t-1], '' before the first step")
      .def_property_readonly("next", [](const KeyStep& s) { return s.at(static_cast<std::ptrdiff_t>(s.t) + 1); },
                             "plan[t+1], '' after the last step")
      .def("abstract", &KeyStep::abstract, py::arg("action"),
           "The action with the scenario's object abstraction applied (stacking: box colours dropped), as the built-in "
           "keyings key it; '' stays ''.")
      .def("__repr__", [](const KeyStep& s) { return "KeyStep(t=" + std::to_string(s.t) + ", action='" + s.at(static_cast<std::ptrdiff_t>(s.t)) + "')"; });

  py::class_<Scene>(m, "Scene",
                    "A task's seeded random initial state, realised in MuJoCo and settled (what `octamp scene` prints).\n"
                    "Scene(task='pouring', seed=3) or Scene(scenario='my/scenario.yaml', seed=3).")
      .def(py::init<const std::optional<std::string>&, const std::optional<std::string>&, std::uint64_t>(), py::arg("task") = py::none(),
           py::arg("scenario") = py::none(), py::arg("seed") = 0)
      .def_property_readonly("task", &Scene::task)
      .def_property_readonly("seed", &Scene::seed)
      .def_property_readonly("facts", &Scene::facts, "the facts read off the settled physics, sorted")
      .def_property_readonly("intended", &Scene::intended, "the symbolic state that was drawn, sorted")
      .def_property_readonly("matches", &Scene::matches, "whether the settled scene shows the drawn state")
      .def_property_readonly("settled_time", &Scene::settled_time, "simulated seconds spent settling")
      .def_property_readonly("objects", &Scene::objects)
      .def_property_readonly("poses", &Scene::poses, "{object: (x, y, z, qw, qx, qy, qz)} of the body frames, metres")
      .def("problem", &Scene::problem, "the PDDL problem of the settled state and the task's goal")
      .def("render", &Scene::render, py::arg("width") = 640, py::arg("height") = 480, py::arg("camera") = "front",
           py::arg("shadows") = true, "A headless frame (OSMesa) as a uint8 array of shape (height, width, 3).");
}
