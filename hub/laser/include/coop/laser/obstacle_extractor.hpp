#pragma once
// Scan -> obstacles: beams become world points in the scan plane; points
// outside the region of interest, on the learned static background or on the
// robots' own bodies are removed; the rest is segmented into clusters (a new
// cluster at a range jump or a gap of missing beams), filtered by size, and
// tracked across scans. Each confirmed track is a stick crossing the plane:
// a line obstacle along the scan-plane normal.
//
// Typical use in the hub, once per scan:
//   extractor.setRobotBodies(bodiesFromProposals);   // POIs in the world
//   const auto tracks = extractor.update(scan, scan.host_time_s);
//   const auto set = extractor.obstacleSet(tracks);  // -> agreement

#include <cstdint>
#include <limits>
#include <vector>

#include "coop/laser/scan.hpp"
#include "coop/laser/scene.hpp"
#include "coop/planner/obstacles.hpp"

namespace coop::laser {

struct ExtractorConfig {
  ScanMount mount = ScanMount::paperDefault();
  /// Region of interest: an axis-aligned world box [m]; points outside are ignored.
  Vec3d roi_min = Vec3d::Constant(-std::numeric_limits<double>::infinity());
  Vec3d roi_max = Vec3d::Constant(std::numeric_limits<double>::infinity());
  float min_range_m = 0.05f;          ///< closer returns are ignored (dust on the window)
  int background_scans = 20;          ///< scans learned as static background (0: none)
  float background_margin_m = 0.05f;  ///< a point is foreground when this much nearer
  double body_radius_m = 0.12;        ///< self-filter: radius around each POI-POI segment
  double object_radius_m = 0.12;      ///< self-filter: radius around each robot's last POI
  double cluster_jump_m = 0.04;       ///< neighbouring points farther apart start a new cluster
  int cluster_max_gap = 2;            ///< missing beams tolerated inside a cluster
  int min_points = 3;                 ///< smaller clusters are noise
  double max_diameter_m = 0.25;       ///< larger clusters are not sticks
  double gate_m = 0.15;               ///< association distance to a track's prediction
  int confirm_scans = 3;              ///< a track counts after this many hits
  int max_missed = 3;                 ///< a track is dropped after this many misses in a row
  double alpha = 0.85;                ///< position gain of the alpha-beta tracker
  double beta = 0.3;                  ///< velocity gain
};

/// A cluster of one scan: a stick's estimated cross-section.
struct Cluster {
  Vec3d center = Vec3d::Zero();  ///< world [m]: the circle centre behind the visible arc
  double radius = 0.0;           ///< [m], half the chord between the outer points
  int first_beam = 0;
  int last_beam = 0;
  int points = 0;
};

struct TrackedObstacle {
  int id = 0;                      ///< stable across scans
  Vec3d position = Vec3d::Zero();  ///< world [m], in the scan plane
  Vec3d velocity = Vec3d::Zero();  ///< world [m/s]
  double radius = 0.0;             ///< [m]
  int hits = 0;                    ///< scans in which it was seen
  int missed = 0;                  ///< consecutive scans in which it was not
  double last_seen_s = 0.0;
  Vec3d direction = Vec3d::UnitY();  ///< the scan-plane normal (the stick's axis)

  Obstacle<double> obstacle() const { return Obstacle<double>::line(position, direction); }
};

class ObstacleExtractor {
 public:
  explicit ObstacleExtractor(ExtractorConfig config = {});

  /// The robots' current POI chains in the world (base, elbow, wrist, gripper,
  /// object); capsules between consecutive POIs and a sphere around the last
  /// one are removed from every following scan.
  void setRobotBodies(const std::vector<RobotBody>& bodies);

  /// Processes one scan taken at time t_s [s]. Returns the confirmed tracks
  /// (at most kMaxObstacles), nearest to the robots first. While the
  /// background is still being learned it returns nothing.
  std::vector<TrackedObstacle> update(const Scan& scan, double t_s);

  /// The confirmed tracks as the planner's obstacle set (lines along the normal).
  ObstacleSet<double, kMaxObstacles> obstacleSet(const std::vector<TrackedObstacle>& tracks) const;

  /// The previous update's clusters (after the size filter).
  const std::vector<Cluster>& clusters() const { return clusters_; }
  bool backgroundReady() const { return background_ready_; }
  void resetBackground();
  void resetTracks() { tracks_.clear(); }
  const ExtractorConfig& config() const { return config_; }

 private:
  struct Segment {
    Vec3d a, ab;  ///< start, b - a
    double inv_len2;
    double radius2;
  };
  struct Track {
    TrackedObstacle t;
    double last_update_s;
  };
  void prepareGeometry(const Scan& scan);
  void learnBackground(const Scan& scan);
  bool onBody(const Vec3d& p) const;
  void segment(const Scan& scan);
  void track(double t_s);

  ExtractorConfig config_;
  Vec3d normal_;
  // Per-beam geometry, rebuilt when the scan layout changes.
  int layout_first_ = -1, layout_cluster_ = -1, layout_ares_ = -1, layout_afrt_ = -1;
  std::vector<Vec3d> beam_dir_;  ///< unit world direction of each beam
  // Background.
  std::vector<float> bg_samples_;  ///< background_scans x beams
  int bg_count_ = 0;
  std::vector<float> background_;  ///< per-beam background range [m] (inf: none)
  bool background_ready_ = false;
  // Self-filter.
  std::vector<Segment> body_;
  /// Per robot: a box around its inflated capsules and its range in body_
  /// (most points are far from every robot: one box test instead of ~5 capsules).
  struct BodyBox {
    Vec3d lo, hi;
    std::size_t begin, end;
  };
  std::vector<BodyBox> boxes_;
  // Per-scan scratch.
  std::vector<std::uint8_t> keep_;
  std::vector<Vec3d> points_;
  std::vector<Cluster> clusters_;
  std::vector<Track> tracks_;
  int next_id_ = 1;
};

}  // namespace coop::laser
