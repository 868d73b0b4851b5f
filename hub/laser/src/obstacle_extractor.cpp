#include "coop/laser/obstacle_extractor.hpp"

#include <algorithm>
#include <cmath>

namespace coop::laser {
namespace {

constexpr float kInfF = std::numeric_limits<float>::infinity();
constexpr double kQuarterPi = 0.25 * Scan::kPiD;

bool inBox(const Vec3d& p, const Vec3d& lo, const Vec3d& hi) {
  return p.x() >= lo.x() && p.y() >= lo.y() && p.z() >= lo.z() && p.x() <= hi.x() &&
         p.y() <= hi.y() && p.z() <= hi.z();
}

}  // namespace

ObstacleExtractor::ObstacleExtractor(ExtractorConfig config)
    : config_(config), normal_(config.mount.normal()) {}

void ObstacleExtractor::setRobotBodies(const std::vector<RobotBody>& bodies) {
  body_.clear();
  boxes_.clear();
  const double r2 = config_.body_radius_m * config_.body_radius_m;
  const double inflate = std::max(config_.body_radius_m, config_.object_radius_m);
  for (const RobotBody& b : bodies) {
    BodyBox box{Vec3d::Constant(std::numeric_limits<double>::infinity()),
                Vec3d::Constant(-std::numeric_limits<double>::infinity()), body_.size(), 0};
    for (std::size_t i = 0; i + 1 < b.pois.size(); ++i) {
      if (!b.pois[i].allFinite() || !b.pois[i + 1].allFinite()) continue;
      const Vec3d ab = b.pois[i + 1] - b.pois[i];
      const double len2 = ab.squaredNorm();
      body_.push_back(Segment{b.pois[i], ab, len2 > 1e-12 ? 1.0 / len2 : 0.0, r2});
    }
    if (!b.pois.empty() && b.pois.back().allFinite()) {
      body_.push_back(Segment{b.pois.back(), Vec3d::Zero(), 0.0,
                              config_.object_radius_m * config_.object_radius_m});
    }
    for (const Vec3d& p : b.pois) {
      if (!p.allFinite()) continue;
      box.lo = box.lo.cwiseMin(p);
      box.hi = box.hi.cwiseMax(p);
    }
    box.lo.array() -= inflate;
    box.hi.array() += inflate;
    box.end = body_.size();
    if (box.end > box.begin) boxes_.push_back(box);
  }
}

void ObstacleExtractor::resetBackground() {
  bg_count_ = 0;
  background_ready_ = config_.background_scans <= 0;
  background_.assign(beam_dir_.size(), kInfF);
}

void ObstacleExtractor::prepareGeometry(const Scan& scan) {
  if (scan.first_step == layout_first_ && scan.cluster == layout_cluster_ &&
      scan.ares == layout_ares_ && scan.afrt == layout_afrt_ && scan.size() == beam_dir_.size()) {
    return;
  }
  layout_first_ = scan.first_step;
  layout_cluster_ = scan.cluster;
  layout_ares_ = scan.ares;
  layout_afrt_ = scan.afrt;
  const std::size_t n = scan.size();
  beam_dir_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double th = scan.angle(i);
    beam_dir_[i] = config_.mount.w_T_s.R * Vec3d(std::cos(th), std::sin(th), 0.0);
  }
  keep_.resize(n);
  points_.resize(n);
  resetBackground();
}

void ObstacleExtractor::learnBackground(const Scan& scan) {
  const std::size_t n = scan.size();
  const auto total = static_cast<std::size_t>(config_.background_scans);
  if (bg_samples_.size() != total * n) bg_samples_.assign(total * n, kInfF);
  float* row = bg_samples_.data() + static_cast<std::size_t>(bg_count_) * n;
  for (std::size_t i = 0; i < n; ++i) {
    const float r = scan.ranges_m[i];
    row[i] = std::isfinite(r) ? r : kInfF;
  }
  if (++bg_count_ < config_.background_scans) return;
  // Per-beam median: robust to a few scans with something passing through.
  std::vector<float> column(total);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < total; ++k) column[k] = bg_samples_[k * n + i];
    std::nth_element(column.begin(), column.begin() + static_cast<std::ptrdiff_t>(total / 2),
                     column.end());
    background_[i] = column[total / 2];
  }
  background_ready_ = true;
}

bool ObstacleExtractor::onBody(const Vec3d& p) const {
  for (const BodyBox& box : boxes_) {
    if (!inBox(p, box.lo, box.hi)) continue;
    for (std::size_t k = box.begin; k < box.end; ++k) {
      const Segment& s = body_[k];
      const Vec3d ap = p - s.a;
      const double t = std::clamp(ap.dot(s.ab) * s.inv_len2, 0.0, 1.0);
      if ((ap - t * s.ab).squaredNorm() < s.radius2) return true;
    }
  }
  return false;
}

void ObstacleExtractor::segment(const Scan& scan) {
  const std::size_t n = scan.size();
  const Vec3d& origin = config_.mount.w_T_s.p;
  const bool use_bg = config_.background_scans > 0;
  for (std::size_t i = 0; i < n; ++i) {
    const float r = scan.ranges_m[i];
    keep_[i] = 0;
    if (!(r >= config_.min_range_m)) continue;  // NaN fails too
    if (use_bg && !(r < background_[i] - config_.background_margin_m)) continue;
    const Vec3d p = origin + static_cast<double>(r) * beam_dir_[i];
    if (!inBox(p, config_.roi_min, config_.roi_max) || onBody(p)) continue;
    points_[i] = p;
    keep_[i] = 1;
  }

  clusters_.clear();
  const double step = scan.cluster * 2.0 * Scan::kPiD / scan.ares;  // beam spacing [rad]
  std::size_t first = 0, last = 0, count = 0;
  Vec3d sum = Vec3d::Zero();
  auto close = [&] {
    if (count < static_cast<std::size_t>(config_.min_points)) return;
    const double chord = (points_[last] - points_[first]).norm();
    if (chord > config_.max_diameter_m) return;
    const Vec3d mean = sum / static_cast<double>(count);
    const Vec3d ray = mean - origin;
    const double dist = ray.norm();
    // The outer hits lie up to one beam spacing inside the tangents.
    const double radius = 0.5 * chord + 0.5 * dist * step;
    Cluster c;
    // Hits spread evenly across the visible half lie on average pi/4 r in
    // front of the centre.
    c.center = mean + ray / dist * (kQuarterPi * radius);
    c.radius = radius;
    c.first_beam = static_cast<int>(first);
    c.last_beam = static_cast<int>(last);
    c.points = static_cast<int>(count);
    clusters_.push_back(c);
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (!keep_[i]) continue;
    if (count > 0) {
      const std::size_t gap = i - last - 1;
      const double allowed = config_.cluster_jump_m + static_cast<double>(scan.ranges_m[i]) * step *
                                                          static_cast<double>(gap);
      if (gap > static_cast<std::size_t>(config_.cluster_max_gap) ||
          (points_[i] - points_[last]).norm() > allowed) {
        close();
        count = 0;
      }
    }
    if (count == 0) {
      first = i;
      sum.setZero();
    }
    sum += points_[i];
    last = i;
    ++count;
  }
  if (count > 0) close();
}

void ObstacleExtractor::track(double t_s) {
  struct Pair {
    double d;
    std::size_t track, cluster;
  };
  std::vector<Vec3d> predicted(tracks_.size());
  for (std::size_t k = 0; k < tracks_.size(); ++k) {
    const Track& tr = tracks_[k];
    predicted[k] = tr.t.position + tr.t.velocity * (t_s - tr.last_update_s);
  }
  std::vector<Pair> pairs;
  for (std::size_t k = 0; k < tracks_.size(); ++k) {
    for (std::size_t c = 0; c < clusters_.size(); ++c) {
      const double d = (clusters_[c].center - predicted[k]).norm();
      if (d < config_.gate_m) pairs.push_back(Pair{d, k, c});
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.d < b.d; });
  std::vector<std::uint8_t> track_used(tracks_.size(), 0), cluster_used(clusters_.size(), 0);
  for (const Pair& p : pairs) {
    if (track_used[p.track] || cluster_used[p.cluster]) continue;
    track_used[p.track] = cluster_used[p.cluster] = 1;
    Track& tr = tracks_[p.track];
    const Cluster& c = clusters_[p.cluster];
    const double dt = t_s - tr.last_update_s;
    const Vec3d residual = c.center - predicted[p.track];
    tr.t.position = predicted[p.track] + config_.alpha * residual;
    if (dt > 1e-6) tr.t.velocity += (config_.beta / dt) * residual;
    tr.t.radius = 0.7 * tr.t.radius + 0.3 * c.radius;
    ++tr.t.hits;
    tr.t.missed = 0;
    tr.t.last_seen_s = t_s;
    tr.last_update_s = t_s;
  }
  for (std::size_t k = 0; k < tracks_.size(); ++k) {
    if (track_used[k]) continue;
    Track& tr = tracks_[k];
    ++tr.t.missed;
    tr.t.position = predicted[k];  // coast on the velocity estimate
    tr.last_update_s = t_s;
  }
  tracks_.erase(std::remove_if(tracks_.begin(), tracks_.end(),
                               [&](const Track& tr) { return tr.t.missed > config_.max_missed; }),
                tracks_.end());
  for (std::size_t c = 0; c < clusters_.size(); ++c) {
    if (cluster_used[c]) continue;
    Track tr;
    tr.t.id = next_id_++;
    tr.t.position = clusters_[c].center;
    tr.t.radius = clusters_[c].radius;
    tr.t.hits = 1;
    tr.t.last_seen_s = t_s;
    tr.t.direction = normal_;
    tr.last_update_s = t_s;
    tracks_.push_back(tr);
  }
}

std::vector<TrackedObstacle> ObstacleExtractor::update(const Scan& scan, double t_s) {
  prepareGeometry(scan);
  if (!background_ready_) {
    learnBackground(scan);
    clusters_.clear();
    return {};
  }
  segment(scan);
  track(t_s);

  std::vector<TrackedObstacle> out;
  for (const Track& tr : tracks_) {
    if (tr.t.hits >= config_.confirm_scans) out.push_back(tr.t);
  }
  auto distanceToBody = [&](const TrackedObstacle& o) {
    double best = std::numeric_limits<double>::infinity();
    for (const Segment& s : body_) {
      const Vec3d ap = o.position - s.a;
      const double t = std::clamp(ap.dot(s.ab) * s.inv_len2, 0.0, 1.0);
      best = std::min(best, (ap - t * s.ab).norm());
    }
    return best;
  };
  std::sort(out.begin(), out.end(), [&](const TrackedObstacle& a, const TrackedObstacle& b) {
    const double da = distanceToBody(a), db = distanceToBody(b);
    return da != db ? da < db : a.id < b.id;
  });
  if (out.size() > kMaxObstacles) out.resize(kMaxObstacles);
  return out;
}

ObstacleSet<double, kMaxObstacles> ObstacleExtractor::obstacleSet(
    const std::vector<TrackedObstacle>& tracks) const {
  ObstacleSet<double, kMaxObstacles> set;
  for (const TrackedObstacle& t : tracks) {
    if (set.push(t.obstacle()) != Status::kOk) break;
  }
  return set;
}

}  // namespace coop::laser
