#include "domino_sim/ros_bridge/sim_node.h"

#include <dynamic_reconfigure/Config.h>
#include <rosgraph_msgs/Clock.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <sys/stat.h>
#include <unistd.h>
#include <limits>
#include <sstream>

#include "domino_sim/core/params.h"

namespace domino_sim {
namespace ros_bridge {

namespace {

constexpr double kTickPeriod = 0.005;  // wall seconds between ticks

volatile std::sig_atomic_t g_stop_signals = 0;

std::string fmt(double v, int prec = 4) {
  std::ostringstream os;
  os.precision(prec);
  os << v;
  return os.str();
}

std::string squarenessText(const core::SimConfig& c) { return core::getParamText(c, "squareness"); }

core::RunnerOptions runnerOptions(const NodeOptions& o) {
  core::RunnerOptions r;
  r.real_time_factor = o.real_time_factor;
  r.frame_rate = o.tf_rate;
  r.state_rate = o.state_rate;
  r.refresh_period = o.tf_refresh_period;
  r.auto_push = o.auto_push;
  return r;
}

}  // namespace

SimNode::SimNode(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(nh),
      pnh_(pnh),
      clock_(1.0),
      tf_(&bag_),
      markers_(pnh_, &bag_),
      contacts_(pnh_, &bag_),
      diag_(nh_, pnh_) {
  // parameters: bad values are reported and replaced by their defaults
  core::SimConfig cfg;
  loadParams(pnh_, &cfg, &opt_, &param_errors_, &param_warnings_);
  for (const std::string& e : param_errors_) ROS_ERROR_STREAM("domino_sim: " << e);
  for (const std::string& w : param_warnings_) ROS_WARN_STREAM("domino_sim: " << w);
  clock_ = EpisodeClock(opt_.clock_start);
  // the reconfigure server writes its fields into the private namespace: remember what was
  // there, so that the next launch on this master reads its own inputs only (restoreParams)
  {
    dynamic_reconfigure::Config msg;
    WaveConfig::__getDefault__().__toMessage__(msg);
    for (const auto& b : msg.bools) reconfigure_keys_.push_back(b.name);
    for (const auto& b : msg.ints) reconfigure_keys_.push_back(b.name);
    for (const auto& b : msg.strs) reconfigure_keys_.push_back(b.name);
    for (const auto& b : msg.doubles) reconfigure_keys_.push_back(b.name);
    for (const std::string& k : reconfigure_keys_) {
      XmlRpc::XmlRpcValue v;
      if (pnh_.getParam(k, v)) params_at_start_.emplace_back(k, v);
    }
  }
  tf_.setFramePrefix(opt_.frame_prefix);
  markers_.setFramePrefix(opt_.frame_prefix);
  contacts_.setFramePrefix(opt_.frame_prefix);

  if (opt_.publish_clock) clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 100);
  state_pub_ = pnh_.advertise<domino_sim::WaveState>("wave_state", 10, true);
  srv_restart_ = pnh_.advertiseService("restart", &SimNode::onRestart, this);
  srv_pause_ = pnh_.advertiseService("pause", &SimNode::onPause, this);
  srv_resume_ = pnh_.advertiseService("resume", &SimNode::onResume, this);
  srv_step_ = pnh_.advertiseService("step", &SimNode::onStep, this);
  srv_push_ = pnh_.advertiseService("push", &SimNode::onPush, this);
  srv_record_ = pnh_.advertiseService("record", &SimNode::onRecord, this);
  srv_push_domino_ = pnh_.advertiseService("push_domino", &SimNode::onPushDomino, this);
  clicked_sub_ = nh_.subscribe("/clicked_point", 10, &SimNode::onClickedPoint, this);

  if (opt_.record) {
    const std::string err = bag_.open(opt_.bag, opt_.record_overwrite);
    if (err.empty())
      ROS_INFO_STREAM("domino_sim: recording to " << opt_.bag);
    else
      ROS_ERROR_STREAM("domino_sim: " << err << "; not recording");
  }

  runner_ = std::make_unique<core::EpisodeRunner>(
      runnerOptions(opt_), [] { return ros::WallTime::now().toSec(); },
      static_cast<core::RunnerSink*>(this));
  std::string err = runner_->start(cfg);
  if (!err.empty()) {
    // the configuration passed validation, so this is a bug or an exotic scene
    ROS_ERROR_STREAM("domino_sim: " << err << "; starting the paper's default scene");
    runner_->start(core::SimConfig());
  }

  diag_.setHardwareID("domino_sim");
  diag_.add("simulation", this, &SimNode::diagnose);

  dr_ = std::make_unique<dynamic_reconfigure::Server<WaveConfig>>(dr_mutex_, pnh_);
  dr_->setCallback([this](WaveConfig& c, uint32_t level) { onReconfigure(c, level); });
  dr_->updateConfig(currentConfig());

  timer_ = nh_.createWallTimer(ros::WallDuration(kTickPeriod), &SimNode::tick, this);
  const core::SimConfig& c = runner_->config();
  ROS_INFO_STREAM("domino_sim: " << runner_->world().bodyCount() << " dominoes"
                  << (c.scene.layout.empty() ? "" : " (layout " + c.scene.layout + ")") << ", s = " << c.scene.spacing_ratio
                  << ", squareness [" << squarenessText(c) << "], real-time factor "
                  << opt_.real_time_factor << (opt_.auto_push ? "" : ", waiting for ~push"));
}

SimNode::~SimNode() { restoreParams(); }

void SimNode::restoreParams() {
  if (reconfigure_keys_.empty()) return;
  for (const std::string& k : reconfigure_keys_) {
    auto it = std::find_if(params_at_start_.begin(), params_at_start_.end(),
                           [&](const auto& p) { return p.first == k; });
    if (it != params_at_start_.end())
      pnh_.setParam(k, it->second);
    else
      pnh_.deleteParam(k);
  }
  reconfigure_keys_.clear();
}

void SimNode::requestShutdown(const char* why) {
  // what a clean exit owes the next run: a closed bag, and the parameter server as found
  ROS_INFO_STREAM("domino_sim: " << why << ", shutting down");
  if (runner_) publishState();
  bag_.close();
  restoreParams();
  ros::shutdown();
}

// --- what the runner emits -------------------------------------------------------------

void SimNode::onEpisode(const core::World& w, std::uint32_t episode) {
  // the new episode begins after everything published so far
  if (episode > 1) clock_.newEpisode(1e-3);
  runner_->world().setFloorEvents(opt_.floor_events);
  contacts_.resetCount();
  tf_.reset(w.bodyCount());
  const ros::Time t0 = clock_.stamp(0.0);
  tf_.publishStatic(t0);
  markers_.setScene(w, opt_, t0);
}

void SimNode::onEvents(const core::World& w) {
  contacts_.publish(w.events(), runner_ ? runner_->episode() : 1, clock_);
}

void SimNode::onFrame(const core::World& w, bool refresh_all) {
  const double t = w.time();
  const ros::Time stamp = clock_.stamp(t);
  clock_.publish(clock_pub_, t, &bag_);
  tf_.publish(w, stamp, refresh_all);
  markers_.update(w, stamp, opt_.contact_markers, refresh_all);
}

void SimNode::onState(const core::World&) {
  if (runner_) publishState();
}

void SimNode::onFinished(const core::World& w, core::WaveEnd e) {
  const auto speeds = core::waveSpeeds(w.metrics().contact_times, w.scene().pitch);
  const double v = core::intrinsicSpeed(speeds);
  ROS_INFO_STREAM("domino_sim: episode " << runner_->episode() << " finished at t = " << fmt(w.time())
                  << " s (" << core::toString(e) << "): wave reached domino " << w.metrics().front
                  << " of " << w.bodyCount() << (std::isfinite(v) ? ", v_inf = " + fmt(v) + " m/s" : ""));
}

void SimNode::onError(const core::World& w) { ROS_ERROR_STREAM("domino_sim: " << w.errorMessage()); }

void SimNode::onBehind(bool behind) {
  if (behind) ROS_WARN_STREAM("domino_sim: cannot keep up with real_time_factor " << opt_.real_time_factor);
}

// ---------------------------------------------------------------------------------------

void SimNode::requestStopFromSignal() {
  // a second signal does not wait for the tick
  if (g_stop_signals++ > 0) ros::requestShutdown();
}

void SimNode::tick(const ros::WallTimerEvent&) {
  if (g_stop_signals > 0) {
    requestShutdown("stopped by a signal");
    return;
  }
  runner_->tick();
  clock_.publish(clock_pub_, runner_->world().time(), &bag_);
  diag_.update();
  if (runner_->status() == core::RunStatus::kFinished && opt_.shutdown_on_finish)
    requestShutdown("wave finished (shutdown_on_finish)");
}

std::string SimNode::describe() const {
  const core::SimConfig& c = runner_->config();
  return "episode " + std::to_string(runner_->episode()) + ": " + std::to_string(runner_->world().bodyCount()) +
         " dominoes" + (c.scene.layout.empty() ? "" : " (layout " + c.scene.layout + ")") + ", spacing_ratio " + fmt(c.scene.spacing_ratio) + ", squareness [" +
         squarenessText(c) + "]";
}

void SimNode::publishState() {
  const core::EpisodeRunner& r = *runner_;
  const core::World& w = r.world();
  const core::SimConfig& cfg = r.config();
  const double t = w.time();
  domino_sim::WaveState m;
  m.header.stamp = clock_.stamp(t);
  m.header.frame_id = opt_.frame_prefix + "world";
  m.episode = r.episode();
  m.sim_time = t;
  m.real_time_factor = r.achievedRealTimeFactor();
  m.front = w.metrics().front;
  const auto speeds = core::waveSpeeds(w.metrics().contact_times, w.scene().pitch);
  m.wave_speed = 0.0;
  for (double v : speeds)
    if (std::isfinite(v)) m.wave_speed = v;
  const double vinf = core::intrinsicSpeed(speeds);
  m.v_inf = std::isfinite(vinf) ? vinf : 0.0;
  m.tilt_deg.resize(w.bodyCount());
  for (std::size_t i = 0; i < w.bodyCount(); ++i) m.tilt_deg[i] = w.tilt(i) * 180.0 / M_PI;
  m.awake = w.stats().awake;
  m.contacts = w.stats().contacts;
  m.contact_events = contacts_.sent();
  m.kinetic_energy = w.kineticEnergy();
  m.status = core::toString(r.status());
  if (w.status() == core::WorldStatus::kError)
    m.message = w.errorMessage();
  else if (r.behind())
    m.message = "falling behind: achieved real-time factor " + fmt(r.achievedRealTimeFactor(), 3) +
                " of " + fmt(opt_.real_time_factor, 3) + " requested";
  m.count = w.bodyCount();
  m.spacing_ratio = cfg.scene.spacing_ratio;
  m.squareness.assign(cfg.domino.squareness.begin(), cfg.domino.squareness.end());
  m.pitch = w.scene().pitch;
  m.end_reason = core::toString(r.endReason());
  m.end_time = std::isfinite(r.endTime()) ? r.endTime() : 0.0;
  m.pushed = r.pushed();
  state_pub_.publish(m);
  bag_.write(state_pub_.getTopic(), m.header.stamp, m);
}

std::string SimNode::restartFields(const Restart::Request& req, std::vector<core::ParamAssignment>* kv) const {
  // a field left at 0 (or empty) keeps its current value; `params` can set any value, 0 too
  if (req.spacing_ratio != 0.0) kv->emplace_back("spacing_ratio", req.spacing_ratio);
  if (!req.squareness.empty()) {
    if (req.squareness.size() != 1 && req.squareness.size() != 3)
      return "squareness: " + std::to_string(req.squareness.size()) +
             " values; allowed empty, one value or three (m, n, p), each in " +
             core::simParamTable().find("squareness")->info.bounds.text();
    kv->emplace_back("squareness", std::vector<double>(req.squareness.begin(), req.squareness.end()));
  }
  if (req.count != 0) kv->emplace_back("count", static_cast<std::int64_t>(req.count));
  if (req.seed != 0) kv->emplace_back("seed", static_cast<std::int64_t>(req.seed));
  if (req.mu_dd != 0.0) kv->emplace_back("mu_dd", req.mu_dd);
  if (req.mu_df != 0.0) kv->emplace_back("mu_df", req.mu_df);
  if (req.restitution != 0.0) kv->emplace_back("restitution", req.restitution);
  if (req.omega0 != 0.0) kv->emplace_back("omega0", req.omega0);
  if (!req.layout.empty()) {
    // a file, or the YAML text of a layout (kept in ROS_HOME, so that the episode names a file)
    std::string path = req.layout;
    if (!std::ifstream(path).good()) {
      if (req.layout.find(':') == std::string::npos)
        return "layout: cannot read '" + req.layout + "' (and it is not the YAML text of a layout)";
      const char* home = std::getenv("ROS_HOME");
      const std::string dir = std::string(home ? home : "/tmp") + "/domino_sim_layouts";
      mkdir(dir.c_str(), 0755);
      path = dir + "/restart_" + std::to_string(::getpid()) + "_" + std::to_string(runner_->episode() + 1) + ".yaml";
      std::ofstream f(path);
      f << req.layout << "\n";
      if (!f) return "layout: cannot write the layout text to '" + path + "'";
    }
    kv->emplace_back("layout", path);
  }
  return "";
}

bool SimNode::onRestart(Restart::Request& req, Restart::Response& res) {
  std::vector<core::ParamAssignment> kv;
  std::vector<std::string> warnings;
  std::string err = restartFields(req, &kv);
  if (err.empty()) {
    for (const std::string& p : req.params)
      if (p.find('=') == std::string::npos) {
        err = "params: '" + p + "' is not key=value (e.g. \"mu_dd=0\", \"kn=1e5\", \"dt=2e-5\")";
        break;
      }
  }
  if (err.empty()) err = runner_->restart(kv, req.params, &warnings);
  if (!err.empty()) {
    res.success = false;
    res.message = err + "; the running scene goes on unchanged";
    last_refusal_ = "restart refused: " + res.message;
    ROS_WARN_STREAM("domino_sim: " << last_refusal_);
    return true;
  }
  last_refusal_.clear();
  res.success = true;
  res.message = describe();
  // what the params request set, as it runs now
  std::string set;
  for (const std::string& p : req.params) {
    const std::string key = p.substr(0, p.find('='));
    if (!core::simParamTable().find(key)) continue;  // retired: its warning says so
    set += (set.empty() ? "" : ", ") + key + "=" + core::getParamText(runner_->config(), key);
  }
  if (!set.empty()) res.message += "; " + set;
  for (const std::string& w : warnings) res.message += "; warning: " + w;
  ROS_INFO_STREAM("domino_sim: restart: " << res.message);
  dr_->updateConfig(currentConfig());
  return true;
}

bool SimNode::onPause(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  runner_->pause();
  res.success = true;
  res.message = "paused at sim_time " + fmt(runner_->world().time(), 6);
  return true;
}

bool SimNode::onResume(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  runner_->resume();
  res.success = true;
  res.message = "running from sim_time " + fmt(runner_->world().time(), 6);
  return true;
}

bool SimNode::onStep(Step::Request& req, Step::Response& res) {
  res.sim_time = runner_->world().time();
  if (runner_->status() != core::RunStatus::kPaused) {
    res.success = false;
    res.message = "step works only while paused; call ~pause first";
    return true;
  }
  if (req.steps < 1 || req.steps > 1000000) {
    res.success = false;
    res.message = "steps: " + std::to_string(req.steps) + " is out of range; allowed [1, 1000000]";
    return true;
  }
  const std::uint64_t done = runner_->step(req.steps);
  res.sim_time = runner_->world().time();
  res.success = done == req.steps;
  res.message = res.success ? "advanced " + std::to_string(done) + " steps"
                            : "stopped after " + std::to_string(done) + " steps: " + runner_->world().errorMessage();
  return true;
}

bool SimNode::onPush(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  if (!runner_->push()) {
    res.success = false;
    res.message = "the scene is in error (" + runner_->world().errorMessage() + "); restart it first";
    return true;
  }
  res.success = true;
  res.message = "pushed domino_1 with " + fmt(runner_->pushOmega(0.0)) + " rad/s";
  return true;
}

bool SimNode::onPushDomino(PushDomino::Request& req, PushDomino::Response& res) {
  res.success = false;
  if (!(req.omega >= 0.0 && req.omega <= 200.0)) {
    res.message = "omega: " + fmt(req.omega) + " is out of range; allowed [0, 200] rad/s (0: omega0)";
    return true;
  }
  if (req.domino < 1) {
    res.message = "domino: 0 is out of range; allowed [1, " + std::to_string(runner_->world().bodyCount()) + "]";
    return true;
  }
  const std::size_t i = req.domino - 1;
  core::Vec3 dir;
  const core::Vec3* d = nullptr;
  if (req.direction == "backward") {
    if (i < runner_->world().bodyCount()) {
      dir = -runner_->world().state().q[i].toRotationMatrix().col(0);
      d = &dir;
    }
  } else if (!req.direction.empty() && req.direction != "forward") {
    char* end = nullptr;
    const double deg = std::strtod(req.direction.c_str(), &end);
    if (end == req.direction.c_str() || *end != '\0' || !std::isfinite(deg)) {
      res.message = "direction: '" + req.direction + "' is not allowed; allowed forward, backward or a heading in degrees";
      return true;
    }
    dir = core::Vec3(std::cos(deg * M_PI / 180.0), std::sin(deg * M_PI / 180.0), 0.0);
    d = &dir;
  }
  const std::string err = runner_->pushDomino(i, req.omega, d);
  if (!err.empty()) {
    res.message = err;
    return true;
  }
  res.success = true;
  res.message = "pushed " + dominoFrame(opt_.frame_prefix, i) + " " +
                (req.direction.empty() ? std::string("forward") : req.direction);
  return true;
}

void SimNode::onClickedPoint(const geometry_msgs::PointStamped& p) {
  // the nearest domino on the floor plane, in this scene's world frame (a click in another
  // scene's frame, or further than a domino height from every domino, pushes nothing)
  const std::string frame = p.header.frame_id.empty() ? opt_.frame_prefix + "world" : p.header.frame_id;
  if (frame != opt_.frame_prefix + "world" && !(opt_.frame_prefix.empty() && frame == "/world")) return;
  const core::World& w = runner_->world();
  std::size_t best = w.bodyCount();
  double best_d = 0.0;
  for (std::size_t i = 0; i < w.bodyCount(); ++i) {
    const double d = std::hypot(w.state().x[i].x() - p.point.x, w.state().x[i].y() - p.point.y);
    if (best == w.bodyCount() || d < best_d) best = i, best_d = d;
  }
  if (best == w.bodyCount() || best_d > runner_->config().domino.height * 2.0) return;
  const std::string err = runner_->pushDomino(best, 0.0, nullptr);
  if (err.empty())
    ROS_INFO_STREAM("domino_sim: /clicked_point pushed " << dominoFrame(opt_.frame_prefix, best) << " along its row");
  else
    ROS_WARN_STREAM("domino_sim: /clicked_point: " << err);
}

std::string SimNode::startRecording() {
  pnh_.param("bag", opt_.bag, opt_.bag);  // the path may have been set since start-up
  pnh_.param("record_overwrite", opt_.record_overwrite, opt_.record_overwrite);
  const std::string err = bag_.open(opt_.bag, opt_.record_overwrite);
  if (!err.empty()) return err;
  // what a reader needs from the start: static TF, every frame, the whole drawing
  const core::World& w = runner_->world();
  const ros::Time stamp = clock_.stamp(w.time());
  tf_.publishStatic(stamp);
  tf_.reset(w.bodyCount());
  onFrame(w, true);
  markers_.publishAll(w, stamp);
  publishState();
  return "";
}

bool SimNode::onRecord(std_srvs::SetBool::Request& req, std_srvs::SetBool::Response& res) {
  if (req.data) {
    if (bag_.isOpen()) {
      res.success = true;
      res.message = "already recording to " + bag_.path();
      return true;
    }
    const std::string err = startRecording();
    res.success = err.empty();
    res.message = err.empty() ? "recording to " + opt_.bag : err;
  } else {
    const std::string path = bag_.path();
    const bool was = bag_.isOpen();
    const std::uint64_t n = bag_.messages();
    bag_.close();
    res.success = bag_.error().empty();
    res.message = was ? "closed " + path + " (" + std::to_string(n) + " messages)" : "not recording";
    if (!bag_.error().empty()) res.message = bag_.error();
  }
  return true;
}

WaveConfig SimNode::currentConfig() const {
  const core::SimConfig& cfg = runner_->config();
  WaveConfig c;
  c.count = cfg.scene.count;
  c.spacing_ratio = cfg.scene.spacing_ratio;
  c.squareness = squarenessText(cfg);
  c.seed = static_cast<int>(std::min<std::uint64_t>(cfg.scene.seed, 2147483647u));
  c.mu_dd = cfg.contact.mu_dd;
  c.mu_df = cfg.contact.mu_df;
  c.restitution = core::restitutionFromEta(cfg.contact.eta_n);
  c.omega0 = cfg.scene.omega0;
  c.friction_model = core::toString(cfg.contact.friction_model);
  c.mass_model = core::toString(cfg.domino.mass_model);
  c.real_time_factor = opt_.real_time_factor;
  c.tf_rate = opt_.tf_rate;
  c.state_rate = opt_.state_rate;
  c.contact_markers = opt_.contact_markers;
  c.floor_events = opt_.floor_events;
  return c;
}

void SimNode::onReconfigure(WaveConfig& c, uint32_t level) {
  if (!dr_initialized_) {
    // the server's first call carries its defaults (or values a former run left on the
    // parameter server): show what runs instead, which came from the launch inputs only
    dr_initialized_ = true;
    c = currentConfig();
    return;
  }
  const WaveConfig cur = currentConfig();
  std::vector<std::string> refused;
  // live options, each checked against the node's table
  auto live = [&](const char* key, const core::ParamValue& v, auto apply) {
    NodeOptions o = opt_;
    const std::string err = nodeParamTable().set(o, key, v);
    if (err.empty())
      apply(o);
    else
      refused.push_back(err);
  };
  if (c.real_time_factor != cur.real_time_factor)
    live("real_time_factor", c.real_time_factor, [&](const NodeOptions& o) {
      opt_.real_time_factor = o.real_time_factor;
      runner_->setRealTimeFactor(o.real_time_factor);
    });
  if (c.tf_rate != cur.tf_rate)
    live("tf_rate", c.tf_rate, [&](const NodeOptions& o) { opt_.tf_rate = o.tf_rate; });
  if (c.state_rate != cur.state_rate)
    live("state_rate", c.state_rate, [&](const NodeOptions& o) { opt_.state_rate = o.state_rate; });
  runner_->setRates(opt_.tf_rate, opt_.state_rate);
  opt_.contact_markers = c.contact_markers;
  if (c.floor_events != opt_.floor_events) {
    opt_.floor_events = c.floor_events;
    runner_->world().setFloorEvents(opt_.floor_events);
  }
  // scene fields restart the scene, through the same path as ~restart
  if (level & 1) {
    // only the fields that differ from what runs (a seed beyond int range, or eta_n's
    // restitution round trip, must not change by being shown)
    std::vector<core::ParamAssignment> kv;
    std::string err;
    if (c.count != cur.count) kv.emplace_back("count", static_cast<std::int64_t>(c.count));
    if (c.spacing_ratio != cur.spacing_ratio) kv.emplace_back("spacing_ratio", c.spacing_ratio);
    if (c.squareness != cur.squareness) {
      // the one text field: "m,n,p" or one value, parsed at this edge
      core::ParamValue v;
      err = core::parseParam(core::simParamTable().find("squareness")->info, c.squareness, &v);
      kv.emplace_back("squareness", v);
    }
    if (c.seed != cur.seed) kv.emplace_back("seed", static_cast<std::int64_t>(c.seed));
    if (c.mu_dd != cur.mu_dd) kv.emplace_back("mu_dd", c.mu_dd);
    if (c.mu_df != cur.mu_df) kv.emplace_back("mu_df", c.mu_df);
    if (c.restitution != cur.restitution) kv.emplace_back("restitution", c.restitution);
    if (c.omega0 != cur.omega0) kv.emplace_back("omega0", c.omega0);
    if (c.friction_model != cur.friction_model) kv.emplace_back("friction_model", c.friction_model);
    if (c.mass_model != cur.mass_model) kv.emplace_back("mass_model", c.mass_model);
    if (err.empty() && !kv.empty()) err = runner_->restart(kv);
    if (!err.empty()) refused.push_back(err);
  }
  if (!refused.empty()) {
    std::string all;
    for (const std::string& r : refused) all += (all.empty() ? "" : "; ") + r;
    last_refusal_ = "reconfigure refused: " + all + "; the running scene goes on";
    ROS_ERROR_STREAM("domino_sim: " << last_refusal_);
    diag_.force_update();
  } else {
    last_refusal_.clear();
  }
  // the reply (and the server's parameters) show what runs: a refused value is reverted
  c = currentConfig();
}

void SimNode::diagnose(diagnostic_updater::DiagnosticStatusWrapper& s) {
  const core::EpisodeRunner& r = *runner_;
  const core::World& w = r.world();
  if (w.status() == core::WorldStatus::kError) {
    s.summary(diagnostic_msgs::DiagnosticStatus::ERROR, w.errorMessage());
  } else if (!last_refusal_.empty()) {
    s.summary(diagnostic_msgs::DiagnosticStatus::WARN, last_refusal_);
  } else if (!param_errors_.empty()) {
    s.summaryf(diagnostic_msgs::DiagnosticStatus::WARN, "%zu parameter errors at start-up (defaults used)",
               param_errors_.size());
  } else if (!param_warnings_.empty()) {
    s.summaryf(diagnostic_msgs::DiagnosticStatus::WARN, "%zu parameter warnings at start-up",
               param_warnings_.size());
  } else if (r.behind()) {
    s.summaryf(diagnostic_msgs::DiagnosticStatus::WARN,
               "falling behind: achieved real-time factor %.2f of %.2f requested",
               r.achievedRealTimeFactor(), opt_.real_time_factor);
  } else {
    s.summaryf(diagnostic_msgs::DiagnosticStatus::OK, "%s, real-time factor %.2f",
               core::toString(r.status()), r.achievedRealTimeFactor());
  }
  s.add("episode", r.episode());
  s.add("sim_time", w.time());
  s.add("front", w.metrics().front);
  s.add("end_reason", std::string(core::toString(r.endReason())));
  s.add("awake", w.stats().awake);
  s.add("contact_events", contacts_.sent());
  s.add("solver_fallbacks", w.stats().fallbacks);
  s.add("behind_ticks", r.behindTicks());
  s.add("recording", bag_.isOpen() ? bag_.path() : std::string("off"));
  s.add("last_refusal", last_refusal_.empty() ? std::string("none") : last_refusal_);
  for (std::size_t k = 0; k < param_errors_.size(); ++k)
    s.add("parameter error " + std::to_string(k + 1), param_errors_[k]);
  for (std::size_t k = 0; k < param_warnings_.size(); ++k)
    s.add("parameter warning " + std::to_string(k + 1), param_warnings_[k]);
}

}  // namespace ros_bridge
}  // namespace domino_sim
