#include "vtk_shapes.h"

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyLine.h>
#include <vtkProperty.h>
#include <vtkUnsignedCharArray.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace ringcal::ui {

Rgb LayerColour(int layer) {
  static const Rgb palette[] = {{230, 85, 13},   {49, 163, 84},   {49, 130, 189},  {222, 45, 38},
                                {117, 107, 177}, {253, 174, 107}, {116, 196, 118}, {158, 202, 225}};
  return palette[static_cast<size_t>(std::max(0, layer)) % 8];
}

Rgb WeightColour(double w) {
  w = std::clamp(w, 0.0, 1.0);
  return {static_cast<unsigned char>(255 * (1 - w)), static_cast<unsigned char>(220 * w), 40};
}

vtkSmartPointer<vtkActor> PointCloud(const std::vector<Eigen::Vector3d>& points,
                                     const std::vector<Rgb>& colours, float size) {
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> verts;
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetNumberOfComponents(3);
  for (size_t i = 0; i < points.size(); ++i) {
    const vtkIdType id = pts->InsertNextPoint(points[i].data());
    verts->InsertNextCell(1, &id);
    rgb->InsertNextTypedTuple(colours[i].data());
  }
  vtkNew<vtkPolyData> data;
  data->SetPoints(pts);
  data->SetVerts(verts);
  data->GetPointData()->SetScalars(rgb);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(data);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetPointSize(size);
  return actor;
}

vtkSmartPointer<vtkActor> Polyline(const std::vector<Eigen::Vector3d>& points, const Rgb& colour,
                                   float width, bool closed) {
  vtkNew<vtkPoints> pts;
  vtkNew<vtkPolyLine> line;
  for (const Eigen::Vector3d& p : points) pts->InsertNextPoint(p.data());
  const size_t n = points.size() + (closed ? 1 : 0);
  line->GetPointIds()->SetNumberOfIds(static_cast<vtkIdType>(n));
  for (size_t i = 0; i < n; ++i)
    line->GetPointIds()->SetId(static_cast<vtkIdType>(i),
                               static_cast<vtkIdType>(i % points.size()));
  vtkNew<vtkCellArray> cells;
  cells->InsertNextCell(line);
  vtkNew<vtkPolyData> data;
  data->SetPoints(pts);
  data->SetLines(cells);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(data);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(colour[0] / 255.0, colour[1] / 255.0, colour[2] / 255.0);
  actor->GetProperty()->SetLineWidth(width);
  return actor;
}

std::vector<Eigen::Vector3d> CirclePoints(const Eigen::Vector3d& c, const Eigen::Vector3d& n,
                                          double r) {
  const Eigen::Vector3d e1 = n.unitOrthogonal(), e2 = n.cross(e1);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 96; ++i) {
    const double a = 2 * M_PI * i / 96;
    pts.push_back(c + r * (std::cos(a) * e1 + std::sin(a) * e2));
  }
  return pts;
}

vtkSmartPointer<vtkActor> Pane(const Eigen::Vector3d& origin, const Eigen::Vector3d& p1,
                               const Eigen::Vector3d& p2) {
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(origin.x(), origin.y(), origin.z());
  plane->SetPoint1(p1.x(), p1.y(), p1.z());
  plane->SetPoint2(p2.x(), p2.y(), p2.z());
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(plane->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.55, 0.6, 0.7);
  actor->GetProperty()->SetOpacity(0.18);
  return actor;
}

}  // namespace ringcal::ui
