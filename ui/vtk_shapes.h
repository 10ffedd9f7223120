// The VTK shapes the 3D lidar view draws: coloured point clouds, polylines, a circle's points and
// a board's translucent pane, each one actor.
#pragma once

#include <vtkActor.h>
#include <vtkSmartPointer.h>

#include <Eigen/Core>
#include <array>
#include <vector>

namespace ringcal::ui {

using Rgb = std::array<unsigned char, 3>;

// The colour of a layer (eight, repeating).
Rgb LayerColour(int layer);
// Black (weight 0, ignored by the fit) through red to green (weight 1).
Rgb WeightColour(double w);

// Points of the given colours (one each), `size` pixels.
vtkSmartPointer<vtkActor> PointCloud(const std::vector<Eigen::Vector3d>& points,
                                     const std::vector<Rgb>& colours, float size);
// A line through the points, back to the first when closed.
vtkSmartPointer<vtkActor> Polyline(const std::vector<Eigen::Vector3d>& points, const Rgb& colour,
                                   float width, bool closed);
// 96 points of the circle of centre c, normal n and radius r.
std::vector<Eigen::Vector3d> CirclePoints(const Eigen::Vector3d& c, const Eigen::Vector3d& n,
                                          double r);
// A translucent grey pane of a board's plane: the parallelogram of origin, p1 and p2.
vtkSmartPointer<vtkActor> Pane(const Eigen::Vector3d& origin, const Eigen::Vector3d& p1,
                               const Eigen::Vector3d& p2);

}  // namespace ringcal::ui
