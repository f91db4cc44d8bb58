#include "domino_sim/ros_bridge/sim_node.h"

#include <rosgraph_msgs/Clock.h>

#include <cmath>
#include <limits>
#include <sstream>

#include "domino_sim/core/params.h"

namespace domino_sim {
namespace ros_bridge {

namespace {

constexpr double kTickPeriod = 0.005;  // wall seconds between ticks
constexpr double kTickBudget = 0.004;  // wall seconds of stepping per tick at most

std::string fmt(double v, int prec = 4) {
  std::ostringstream os;
  os.precision(prec);
  os << v;
  return os.str();
}

std::string squarenessText(const core::SimConfig& c) { return core::getParamText(c, "squareness"); }

// Set typed values in order, then check the whole config; "" or the first error.
std::string applyAll(const std::vector<std::pair<std::string, core::ParamValue>>& kv, core::SimConfig* cfg) {
  for (const auto& p : kv) {
    const std::string err = core::setParam(*cfg, p.first, p.second);
    if (!err.empty()) return err;
  }
  return core::validateConfig(*cfg);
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
  loadParams(pnh_, &cfg_, &opt_, &param_errors_, &param_warnings_);
  for (const std::string& e : param_errors_) ROS_ERROR_STREAM("domino_sim: " << e);
  for (const std::string& w : param_warnings_) ROS_WARN_STREAM("domino_sim: " << w);
  clock_ = EpisodeClock(opt_.clock_start);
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

  if (opt_.record) {
    const std::string err = bag_.open(opt_.bag, opt_.record_overwrite);
    if (err.empty())
      ROS_INFO_STREAM("domino_sim: recording to " << opt_.bag);
    else
      ROS_ERROR_STREAM("domino_sim: " << err << "; not recording");
  }

  std::string err;
  if (!startEpisode(cfg_, &err)) {
    // the configuration passed validation, so this is a bug or an exotic scene
    ROS_ERROR_STREAM("domino_sim: " << err << "; starting the paper's default scene");
    startEpisode(core::SimConfig(), &err);
  }

  diag_.setHardwareID("domino_sim");
  diag_.add("simulation", this, &SimNode::diagnose);

  dr_ = std::make_unique<dynamic_reconfigure::Server<WaveConfig>>(dr_mutex_, pnh_);
  dr_->setCallback([this](WaveConfig& c, uint32_t level) { onReconfigure(c, level); });
  dr_->updateConfig(currentConfig());

  timer_ = nh_.createWallTimer(ros::WallDuration(kTickPeriod), &SimNode::tick, this);
  ROS_INFO_STREAM("domino_sim: " << cfg_.scene.count << " dominoes, s = " << cfg_.scene.spacing_ratio
                  << ", squareness [" << squarenessText(cfg_) << "], real-time factor "
                  << opt_.real_time_factor << (opt_.auto_push ? "" : ", waiting for ~push"));
}

core::SimConfig SimNode::sceneConfigFor(const core::SimConfig& cfg) const {
  // without auto_push the row is built standing; ~push gives domino 1 its omega0 later
  core::SimConfig c = cfg;
  if (!opt_.auto_push) c.scene.omega0 = 0.0;
  return c;
}

bool SimNode::startEpisode(const core::SimConfig& cfg, std::string* err) {
  std::unique_ptr<core::World> w;
  try {
    w = std::make_unique<core::World>(sceneConfigFor(cfg));
  } catch (const std::exception& ex) {
    *err = ex.what();
    return false;
  }
  // the new episode begins after everything published so far
  if (episode_ > 0) clock_.newEpisode(1e-3);
  ++episode_;
  cfg_ = cfg;
  world_ = std::move(w);
  world_->setFloorEvents(opt_.floor_events);
  pushed_ = opt_.auto_push && cfg_.scene.omega0 > 0.0;
  finished_ = false;
  still_since_ = -1.0;
  error_logged_ = false;
  contacts_.resetCount();
  tf_.reset(world_->bodyCount());
  const ros::Time t0 = clock_.stamp(0.0);
  tf_.publishStatic(t0);
  markers_.setScene(*world_, opt_, t0);
  next_tf_ = next_state_ = next_refresh_ = 0.0;
  rtf_wall_ = ros::WallTime::now();
  rtf_sim_ = 0.0;
  reanchor();
  publishFrame(true);
  publishState();
  return true;
}

void SimNode::reanchor() {
  wall_anchor_ = ros::WallTime::now();
  sim_anchor_ = world_ ? world_->state().time : 0.0;
}

std::string SimNode::status() const {
  if (world_->status() == core::WorldStatus::kError) return "error";
  if (paused_) return "paused";
  if (finished_) return "finished";
  return "running";
}

void SimNode::tick(const ros::WallTimerEvent&) {
  if (world_->status() == core::WorldStatus::kError || paused_) {
    diag_.update();
    return;
  }
  const ros::WallTime now = ros::WallTime::now();
  const double rtf = opt_.real_time_factor;
  const double target = rtf > 0.0 ? sim_anchor_ + (now - wall_anchor_).toSec() * rtf
                                  : std::numeric_limits<double>::infinity();
  advance(target, now + ros::WallDuration(kTickBudget));
  // falling behind by more than 50 ms of wall time: say so, and do not build up a debt
  if (rtf > 0.0 && world_->state().time < target - 0.05 * rtf) {
    if (!behind_) ROS_WARN_STREAM("domino_sim: cannot keep up with real_time_factor " << rtf);
    behind_ = true;
    ++behind_ticks_;
    reanchor();
  } else if (rtf > 0.0) {
    behind_ = false;
  }
  clock_.publish(clock_pub_, world_->state().time, &bag_);
  diag_.update();
  if (finished_ && opt_.shutdown_on_finish) {
    ROS_INFO("domino_sim: wave finished, shutting down (shutdown_on_finish)");
    publishState();
    bag_.close();
    ros::shutdown();
  }
}

void SimNode::advance(double target, const ros::WallTime& deadline) {
  const double dt = cfg_.solver.dt;
  std::uint64_t steps = 0;
  while (world_->state().time + 0.5 * dt < target) {
    // step to the next publishing instant (or the target), checking the deadline
    const double next = std::min({next_tf_, next_state_, target});
    while (world_->state().time + 0.5 * dt < next || steps == 0) {
      if (!world_->step()) break;
      ++steps;
      if ((steps & 31) == 0 && ros::WallTime::now() > deadline) break;
    }
    drainEvents();
    const double t = world_->state().time;
    if (world_->status() == core::WorldStatus::kError) {
      if (!error_logged_) ROS_ERROR_STREAM("domino_sim: " << world_->errorMessage());
      error_logged_ = true;
      publishState();
      return;
    }
    if (t + 0.5 * dt >= next_tf_) {
      // every frame now and then, in simulated and in wall time (a viewer that joins late
      // sees the standing dominoes within a second even at a low real_time_factor)
      publishFrame(t + 0.5 * dt >= next_refresh_ || ros::WallTime::now() >= next_refresh_wall_);
      next_tf_ += 1.0 / opt_.tf_rate;
      if (next_tf_ <= t) next_tf_ = t + 1.0 / opt_.tf_rate;
    }
    if (t + 0.5 * dt >= next_state_) {
      checkFinished();
      publishState();
      next_state_ += 1.0 / opt_.state_rate;
      if (next_state_ <= t) next_state_ = t + 1.0 / opt_.state_rate;
    }
    if (ros::WallTime::now() > deadline) break;
  }
}

void SimNode::drainEvents() {
  contacts_.publish(world_->events(), episode_, clock_);
  world_->clearEvents();
}

void SimNode::publishFrame(bool refresh_all) {
  const double t = world_->state().time;
  const ros::Time stamp = clock_.stamp(t);
  clock_.publish(clock_pub_, t, &bag_);
  tf_.publish(*world_, stamp, refresh_all);
  markers_.update(*world_, stamp, opt_.contact_markers, refresh_all);
  if (refresh_all) {
    // the sim-time refreshes stay on a grid of tf_refresh_period (no drift by a TF tick each)
    while (next_refresh_ <= t + 0.5 * cfg_.solver.dt) next_refresh_ += opt_.tf_refresh_period;
    next_refresh_wall_ = ros::WallTime::now() + ros::WallDuration(opt_.tf_refresh_period);
  }
}

void SimNode::checkFinished() {
  if (finished_ || !pushed_) return;
  const core::WorldStats& s = world_->stats();
  bool done;
  if (cfg_.solver.sleep) {
    done = s.awake == 0;
  } else {
    // without sleeping: nothing has moved for sleep_time
    const double t = world_->state().time;
    if (world_->kineticEnergy() < opt_.finish_energy) {
      if (still_since_ < 0.0) still_since_ = t;
    } else {
      still_since_ = -1.0;
    }
    done = still_since_ >= 0.0 && t - still_since_ >= cfg_.solver.sleep_time;
  }
  if (!done) return;
  finished_ = true;
  const auto speeds = core::waveSpeeds(world_->metrics().contact_times, world_->scene().pitch);
  const double v = core::intrinsicSpeed(speeds);
  ROS_INFO_STREAM("domino_sim: episode " << episode_ << " finished at t = " << fmt(world_->state().time)
                  << " s: wave reached domino " << world_->metrics().front << " of "
                  << world_->bodyCount() << (std::isfinite(v) ? ", v_inf = " + fmt(v) + " m/s" : ""));
}

void SimNode::publishState() {
  const core::World& w = *world_;
  const double t = w.state().time;
  const ros::WallTime now = ros::WallTime::now();
  const double dw = (now - rtf_wall_).toSec();
  if (dw > 0.05) {
    achieved_rtf_ = (t - rtf_sim_) / dw;
    rtf_wall_ = now;
    rtf_sim_ = t;
  }
  domino_sim::WaveState m;
  m.header.stamp = clock_.stamp(t);
  m.header.frame_id = opt_.frame_prefix + "world";
  m.episode = episode_;
  m.sim_time = t;
  m.real_time_factor = achieved_rtf_;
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
  m.status = status();
  if (w.status() == core::WorldStatus::kError)
    m.message = w.errorMessage();
  else if (behind_)
    m.message = "falling behind: achieved real-time factor " + fmt(achieved_rtf_, 3) + " of " +
                fmt(opt_.real_time_factor, 3) + " requested";
  m.count = w.bodyCount();
  m.spacing_ratio = cfg_.scene.spacing_ratio;
  m.squareness.assign(cfg_.domino.squareness.begin(), cfg_.domino.squareness.end());
  m.pitch = w.scene().pitch;
  state_pub_.publish(m);
  bag_.write(state_pub_.getTopic(), m.header.stamp, m);
}

std::string SimNode::applyRestart(const Restart::Request& req, core::SimConfig* cfg) const {
  // a field left at 0 (or empty) keeps its current value
  std::vector<std::pair<std::string, core::ParamValue>> kv;
  if (req.spacing_ratio != 0.0) kv.emplace_back("spacing_ratio", req.spacing_ratio);
  if (!req.squareness.empty()) {
    if (req.squareness.size() != 1 && req.squareness.size() != 3)
      return "squareness: " + std::to_string(req.squareness.size()) +
             " values; allowed empty, one value or three (m, n, p), each in " +
             core::simParamTable().find("squareness")->info.bounds.text();
    kv.emplace_back("squareness", std::vector<double>(req.squareness.begin(), req.squareness.end()));
  }
  if (req.count != 0) kv.emplace_back("count", static_cast<std::int64_t>(req.count));
  if (req.seed != 0) kv.emplace_back("seed", static_cast<std::int64_t>(req.seed));
  if (req.mu_dd != 0.0) kv.emplace_back("mu_dd", req.mu_dd);
  if (req.mu_df != 0.0) kv.emplace_back("mu_df", req.mu_df);
  if (req.restitution != 0.0) kv.emplace_back("restitution", req.restitution);
  if (req.omega0 != 0.0) kv.emplace_back("omega0", req.omega0);
  return applyAll(kv, cfg);
}

bool SimNode::onRestart(Restart::Request& req, Restart::Response& res) {
  core::SimConfig cfg = cfg_;
  std::string err = applyRestart(req, &cfg);
  if (err.empty() && !startEpisode(cfg, &err)) {
    // World refused the scene: nothing changed
  }
  if (!err.empty()) {
    res.success = false;
    res.message = err + "; the running scene goes on unchanged";
    ROS_WARN_STREAM("domino_sim: restart refused: " << res.message);
    return true;
  }
  res.success = true;
  res.message = "episode " + std::to_string(episode_) + ": " + std::to_string(cfg_.scene.count) +
                " dominoes, spacing_ratio " + fmt(cfg_.scene.spacing_ratio) + ", squareness [" +
                squarenessText(cfg_) + "]";
  ROS_INFO_STREAM("domino_sim: restart: " << res.message);
  dr_->updateConfig(currentConfig());
  return true;
}

bool SimNode::onPause(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  paused_ = true;
  drainEvents();
  publishFrame(false);
  publishState();
  res.success = true;
  res.message = "paused at sim_time " + fmt(world_->state().time, 6);
  return true;
}

bool SimNode::onResume(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  paused_ = false;
  reanchor();
  publishState();
  res.success = true;
  res.message = "running from sim_time " + fmt(world_->state().time, 6);
  return true;
}

bool SimNode::onStep(Step::Request& req, Step::Response& res) {
  res.sim_time = world_->state().time;
  if (!paused_) {
    res.success = false;
    res.message = "step works only while paused; call ~pause first";
    return true;
  }
  if (req.steps < 1 || req.steps > 1000000) {
    res.success = false;
    res.message = "steps: " + std::to_string(req.steps) + " is out of range; allowed [1, 1000000]";
    return true;
  }
  const std::uint64_t done = world_->step(req.steps);
  drainEvents();
  checkFinished();
  publishFrame(false);
  publishState();
  res.sim_time = world_->state().time;
  res.success = done == req.steps;
  res.message = res.success ? "advanced " + std::to_string(done) + " steps"
                            : "stopped after " + std::to_string(done) + " steps: " + world_->errorMessage();
  return true;
}

bool SimNode::onPush(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  if (world_->status() == core::WorldStatus::kError) {
    res.success = false;
    res.message = "the scene is in error (" + world_->errorMessage() + "); restart it first";
    return true;
  }
  const double omega = cfg_.scene.omega0 > 0.0 ? cfg_.scene.omega0 : core::SimConfig().scene.omega0;
  world_->push(0, omega);
  pushed_ = true;
  finished_ = false;
  res.success = true;
  res.message = "pushed domino_1 with " + fmt(omega) + " rad/s";
  return true;
}

std::string SimNode::startRecording() {
  pnh_.param("bag", opt_.bag, opt_.bag);  // the path may have been set since start-up
  pnh_.param("record_overwrite", opt_.record_overwrite, opt_.record_overwrite);
  const std::string err = bag_.open(opt_.bag, opt_.record_overwrite);
  if (!err.empty()) return err;
  // what a reader needs from the start: static TF, every frame, the whole drawing
  const ros::Time stamp = clock_.stamp(world_->state().time);
  tf_.publishStatic(stamp);
  tf_.reset(world_->bodyCount());
  publishFrame(true);
  markers_.publishAll(*world_, stamp);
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
  WaveConfig c;
  c.count = cfg_.scene.count;
  c.spacing_ratio = cfg_.scene.spacing_ratio;
  c.squareness = squarenessText(cfg_);
  c.seed = static_cast<int>(std::min<std::uint64_t>(cfg_.scene.seed, 2147483647u));
  c.mu_dd = cfg_.contact.mu_dd;
  c.mu_df = cfg_.contact.mu_df;
  c.restitution = core::restitutionFromEta(cfg_.contact.eta_n);
  c.omega0 = cfg_.scene.omega0;
  c.friction_model = core::toString(cfg_.contact.friction_model);
  c.mass_model = core::toString(cfg_.domino.mass_model);
  c.real_time_factor = opt_.real_time_factor;
  c.tf_rate = opt_.tf_rate;
  c.state_rate = opt_.state_rate;
  c.contact_markers = opt_.contact_markers;
  c.floor_events = opt_.floor_events;
  return c;
}

void SimNode::onReconfigure(WaveConfig& c, uint32_t level) {
  if (!dr_initialized_) {
    // the server's first call carries its defaults: show what runs instead
    dr_initialized_ = true;
    c = currentConfig();
    return;
  }
  // live options
  if (c.real_time_factor != opt_.real_time_factor) {
    opt_.real_time_factor = c.real_time_factor;
    reanchor();
  }
  opt_.tf_rate = c.tf_rate;
  opt_.state_rate = c.state_rate;
  opt_.contact_markers = c.contact_markers;
  if (c.floor_events != opt_.floor_events) {
    opt_.floor_events = c.floor_events;
    world_->setFloorEvents(opt_.floor_events);
  }
  // scene fields restart the scene
  if (level & 1) {
    const WaveConfig cur = currentConfig();
    core::SimConfig cfg = cfg_;
    // only the fields that differ from what runs (a seed beyond int range, or eta_n's
    // restitution round trip, must not change by being shown)
    std::vector<std::pair<std::string, core::ParamValue>> kv;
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
    if (err.empty()) err = applyAll(kv, &cfg);
    if (err.empty() && !startEpisode(cfg, &err)) {
    }
    if (!err.empty()) ROS_ERROR_STREAM("domino_sim: reconfigure refused: " << err << "; the running scene goes on");
  }
  c = currentConfig();
}

void SimNode::diagnose(diagnostic_updater::DiagnosticStatusWrapper& s) {
  const core::World& w = *world_;
  if (w.status() == core::WorldStatus::kError) {
    s.summary(diagnostic_msgs::DiagnosticStatus::ERROR, w.errorMessage());
  } else if (!param_errors_.empty()) {
    s.summaryf(diagnostic_msgs::DiagnosticStatus::WARN, "%zu parameter errors at start-up (defaults used)",
               param_errors_.size());
  } else if (!param_warnings_.empty()) {
    s.summaryf(diagnostic_msgs::DiagnosticStatus::WARN, "%zu parameter warnings at start-up",
               param_warnings_.size());
  } else if (behind_) {
    s.summaryf(diagnostic_msgs::DiagnosticStatus::WARN,
               "falling behind: achieved real-time factor %.2f of %.2f requested", achieved_rtf_,
               opt_.real_time_factor);
  } else {
    s.summaryf(diagnostic_msgs::DiagnosticStatus::OK, "%s, real-time factor %.2f", status().c_str(),
               achieved_rtf_);
  }
  s.add("episode", episode_);
  s.add("sim_time", w.state().time);
  s.add("front", w.metrics().front);
  s.add("awake", w.stats().awake);
  s.add("contact_events", contacts_.sent());
  s.add("solver_fallbacks", w.stats().fallbacks);
  s.add("behind_ticks", behind_ticks_);
  s.add("recording", bag_.isOpen() ? bag_.path() : std::string("off"));
  for (std::size_t k = 0; k < param_errors_.size(); ++k)
    s.add("parameter error " + std::to_string(k + 1), param_errors_[k]);
  for (std::size_t k = 0; k < param_warnings_.size(); ++k)
    s.add("parameter warning " + std::to_string(k + 1), param_warnings_[k]);
}

}  // namespace ros_bridge
}  // namespace domino_sim
