#include "lidar/board_finder.h"

#include <pcl/ModelCoefficients.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

namespace ringcal::lidar {

namespace {

struct HoleCluster {
  std::vector<Gap> gaps;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  int layers = 0;
};

std::vector<HoleCluster> ClusterGaps(const std::vector<Gap>& gaps, double tolerance) {
  std::vector<HoleCluster> clusters;
  for (const Gap& g : gaps) {
    HoleCluster* home = nullptr;
    for (HoleCluster& c : clusters)
      if ((c.centre - g.Middle()).norm() < tolerance) home = &c;
    if (!home) {
      clusters.emplace_back();
      home = &clusters.back();
    }
    home->gaps.push_back(g);
    home->centre = Eigen::Vector3d::Zero();
    for (const Gap& h : home->gaps) home->centre += h.Middle();
    home->centre /= static_cast<double>(home->gaps.size());
  }
  for (HoleCluster& c : clusters) {
    std::set<int> layers;
    for (const Gap& g : c.gaps) layers.insert(g.layer);
    c.layers = static_cast<int>(layers.size());
  }
  std::sort(clusters.begin(), clusters.end(), [](const HoleCluster& a, const HoleCluster& b) {
    return a.layers != b.layers ? a.layers > b.layers : a.gaps.size() > b.gaps.size();
  });
  return clusters;
}

}  // namespace

std::string FormatPoint(const Eigen::Vector3d& p) {
  char buf[96];
  std::snprintf(buf, sizeof(buf), "(%.2f, %.2f, %.2f) m", p.x(), p.y(), p.z());
  return buf;
}

PlaneFit FitPlane(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : points) cov += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  PlaneFit plane;
  plane.normal = eig.eigenvectors().col(0);
  if (plane.normal.dot(mean) > 0) plane.normal = -plane.normal;  // toward the lidar
  plane.offset = -plane.normal.dot(mean);
  return plane;
}

BoardSearch FindBoard(const std::vector<Beam>& beams, const std::vector<Gap>& gaps,
                      double outer_radius, double board_half_diagonal,
                      const BoardFinderOptions& o) {
  BoardSearch search;
  const std::vector<HoleCluster> holes = ClusterGaps(gaps, outer_radius);
  int examined = 0;
  for (const HoleCluster& hole : holes) {
    if (examined++ >= o.max_candidates) break;
    const std::string where = "at " + FormatPoint(hole.centre);
    // Points around the hole candidate.
    pcl::PointCloud<pcl::PointXYZ>::Ptr region(new pcl::PointCloud<pcl::PointXYZ>);
    std::vector<const Beam*> region_beams;
    const double radius = board_half_diagonal + 0.2;
    for (const Beam& b : beams) {
      if ((b.point - hole.centre).norm() > radius) continue;
      region->push_back(pcl::PointXYZ(static_cast<float>(b.point.x()),
                                      static_cast<float>(b.point.y()),
                                      static_cast<float>(b.point.z())));
      region_beams.push_back(&b);
    }
    if (region->size() < 10) {
      search.rejected.push_back("gaps " + where + ": too few points around them");
      continue;
    }
    pcl::SACSegmentation<pcl::PointXYZ> sac;
    sac.setOptimizeCoefficients(true);
    sac.setModelType(pcl::SACMODEL_PLANE);
    sac.setMethodType(pcl::SAC_RANSAC);
    sac.setDistanceThreshold(o.plane_threshold);
    sac.setMaxIterations(500);
    sac.setInputCloud(region);
    pcl::PointIndices::Ptr inliers(new pcl::PointIndices);
    pcl::ModelCoefficients coefficients;
    sac.segment(*inliers, coefficients);
    if (inliers->indices.size() < 10) {
      search.rejected.push_back("gaps " + where + ": no plane around them");
      continue;
    }
    // The board is the connected part of the plane that holds the gaps.
    pcl::PointCloud<pcl::PointXYZ>::Ptr plane_points(new pcl::PointCloud<pcl::PointXYZ>);
    std::vector<const Beam*> plane_beams;
    for (int i : inliers->indices) {
      plane_points->push_back((*region)[static_cast<size_t>(i)]);
      plane_beams.push_back(region_beams[static_cast<size_t>(i)]);
    }
    pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
    tree->setInputCloud(plane_points);
    pcl::EuclideanClusterExtraction<pcl::PointXYZ> ec;
    ec.setClusterTolerance(o.cluster_tolerance);
    ec.setMinClusterSize(5);
    ec.setSearchMethod(tree);
    ec.setInputCloud(plane_points);
    std::vector<pcl::PointIndices> clusters;
    ec.extract(clusters);
    std::set<const Beam*> sides;
    for (const Gap& g : hole.gaps) sides.insert(g.left), sides.insert(g.right);
    const pcl::PointIndices* board_cluster = nullptr;
    size_t best_sides = 0;
    for (const pcl::PointIndices& c : clusters) {
      size_t n = 0;
      for (int i : c.indices) n += sides.count(plane_beams[static_cast<size_t>(i)]);
      if (n > best_sides) best_sides = n, board_cluster = &c;
    }
    if (!board_cluster) {
      search.rejected.push_back("gaps " + where + ": their sides are not on one plane");
      continue;
    }
    BoardCandidate candidate;
    std::vector<Eigen::Vector3d> pts;
    for (int i : board_cluster->indices) {
      candidate.board.push_back(plane_beams[static_cast<size_t>(i)]);
      pts.push_back(plane_beams[static_cast<size_t>(i)]->point);
    }
    candidate.plane = FitPlane(pts);
    if (std::abs(candidate.plane.normal.z()) > std::cos(o.max_ground_tilt_deg * M_PI / 180)) {
      search.rejected.push_back("plane " + where + ": horizontal, the ground");
      continue;
    }
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& p : pts) mean += p;
    mean /= static_cast<double>(pts.size());
    double extent = 0;
    for (const auto& p : pts) extent = std::max(extent, (p - mean).norm());
    if (extent > 1.3 * board_half_diagonal + 0.1) {
      search.rejected.push_back("plane " + where + ": " + std::to_string(extent).substr(0, 4) +
                                " m across, larger than the board (a wall?)");
      continue;
    }
    std::set<int> layers;
    const std::set<const Beam*> on_board(candidate.board.begin(), candidate.board.end());
    for (const Gap& g : hole.gaps) {
      if (!on_board.count(g.left) || !on_board.count(g.right)) continue;
      candidate.gaps.push_back(g);
      layers.insert(g.layer);
    }
    candidate.layers_with_gaps = static_cast<int>(layers.size());
    if (candidate.gaps.empty()) {
      search.rejected.push_back("plane " + where + ": its gaps are not inside the board");
      continue;
    }
    candidate.centre_guess = Eigen::Vector3d::Zero();
    for (const Gap& g : candidate.gaps) candidate.centre_guess += g.Middle();
    candidate.centre_guess /= static_cast<double>(candidate.gaps.size());
    search.candidates.push_back(std::move(candidate));
  }
  std::stable_sort(search.candidates.begin(), search.candidates.end(),
                   [](const BoardCandidate& a, const BoardCandidate& b) {
                     return a.layers_with_gaps != b.layers_with_gaps
                                ? a.layers_with_gaps > b.layers_with_gaps
                                : a.gaps.size() > b.gaps.size();
                   });
  return search;
}

}  // namespace ringcal::lidar
