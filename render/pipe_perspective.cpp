// The perspective strip (see pipe_perspective.hpp).
#include "render/pipe_perspective.hpp"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCylinderSource.h>
#include <vtkFloatArray.h>
#include <vtkGlyph3DMapper.h>
#include <vtkLight.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRegularPolygonSource.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace pf::render {

namespace {
// The camera's vertical field of view and its elevation above the axis: a narrow view from
// further away keeps the pipe's ends from being stretched; 20 degrees above shows the pipe
// as a tube and the spheres' positions across it.
constexpr double kViewAngleDeg = 15.0, kElevationDeg = 20.0;
}  // namespace

struct PipePerspective::Impl {
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkCylinderSource> tube;
  vtkNew<vtkPolyDataMapper> tube_mapper;
  vtkNew<vtkActor> tube_actor;
  vtkNew<vtkRegularPolygonSource> rim;  // the pipe's two ends, as rings
  vtkNew<vtkPolyDataMapper> rim_mapper;
  vtkNew<vtkActor> rim_in, rim_out;
  vtkNew<vtkPolyData> spheres;  // centres + "radius", "colour"
  vtkNew<vtkSphereSource> ball;
  vtkNew<vtkGlyph3DMapper> ball_mapper;
  vtkNew<vtkActor> ball_actor;
  double built_length = -1, built_diameter = -1, built_aspect = -1;
  double aspect = 1;  // the strip's width over its height, in pixels

  explicit Impl(vtkRenderWindow* window) {
    renderer->SetBackground(0.97, 0.97, 0.97);
    renderer->InteractiveOff();
    window->AddRenderer(renderer);
    tube->SetResolution(96);
    tube->CappingOff();
    tube_mapper->SetInputConnection(tube->GetOutputPort());
    tube_actor->SetMapper(tube_mapper);
    tube_actor->RotateZ(-90);  // the source's axis is y; the pipe's is x
    vtkProperty* glass = tube_actor->GetProperty();
    glass->SetColor(0.55, 0.7, 0.85);
    glass->SetOpacity(0.18);
    glass->SetSpecular(0.3);
    glass->BackfaceCullingOff();
    renderer->AddActor(tube_actor);
    rim->SetNumberOfSides(96);
    rim->GeneratePolygonOff();
    rim->SetNormal(1, 0, 0);
    rim_mapper->SetInputConnection(rim->GetOutputPort());
    for (vtkActor* end : {rim_in.Get(), rim_out.Get()}) {
      end->SetMapper(rim_mapper);
      end->GetProperty()->SetColor(0.3, 0.35, 0.45);
      end->GetProperty()->SetLineWidth(1.5);
      end->GetProperty()->SetLighting(false);
      renderer->AddActor(end);
    }
    ball->SetRadius(1.0);
    ball->SetThetaResolution(24);
    ball->SetPhiResolution(16);
    ball_mapper->SetInputData(spheres);
    ball_mapper->SetSourceConnection(ball->GetOutputPort());
    ball_mapper->SetScaleArray("radius");
    ball_mapper->SetScaleModeToScaleByMagnitude();
    ball_mapper->ScalingOn();
    ball_mapper->OrientOff();
    ball_mapper->SetScalarModeToUsePointFieldData();
    ball_mapper->SelectColorArray("colour");
    ball_mapper->SetColorModeToDirectScalars();
    ball_mapper->ScalarVisibilityOn();
    ball_actor->SetMapper(ball_mapper);
    ball_actor->GetProperty()->SetSpecular(0.2);
    renderer->AddActor(ball_actor);
  }

  // The pipe from x = 0 to L with its axis at height D/2 + offset, and a camera that fits it.
  void build(double length, double diameter, double axis_y) {
    tube->SetRadius(diameter / 2);
    tube->SetHeight(length);
    tube_actor->SetPosition(length / 2, axis_y, 0);
    rim->SetRadius(diameter / 2);
    rim_in->SetPosition(0, axis_y, 0);
    rim_out->SetPosition(length, axis_y, 0);
    const double half_v = kViewAngleDeg / 2 * std::numbers::pi / 180;
    const double half_h = std::atan(std::tan(half_v) * aspect);
    // Far enough that the whole length fits across and the tube (seen from above) up and down.
    const double distance =
        std::max(0.54 * length / std::tan(half_h), 0.58 * diameter / std::tan(half_v));
    const double elevation = kElevationDeg * std::numbers::pi / 180;
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->ParallelProjectionOff();
    camera->SetViewAngle(kViewAngleDeg);
    camera->SetFocalPoint(length / 2, axis_y, 0);
    camera->SetPosition(length / 2, axis_y + distance * std::sin(elevation),
                        distance * std::cos(elevation));
    camera->SetViewUp(0, 1, 0);
    renderer->ResetCameraClippingRange();
    camera->SetClippingRange(0.2 * distance, 2 * distance + length);
    built_length = length;
    built_diameter = diameter;
    built_aspect = aspect;
  }
};

PipePerspective::PipePerspective(vtkRenderWindow* window)
    : impl_(std::make_unique<Impl>(window)) {}

PipePerspective::~PipePerspective() = default;

void PipePerspective::place(double x0, double y0, double x1, double y1) {
  impl_->renderer->SetViewport(x0, y0, x1, y1);
  const int* size = impl_->renderer->GetRenderWindow()->GetSize();
  impl_->aspect = ((x1 - x0) * size[0]) / std::max(1.0, (y1 - y0) * size[1]);
}

void PipePerspective::update(const FrameData& frame, std::span<const Rgb> colours) {
  const bool shown = frame.pipe_diameter_m > 0;
  impl_->renderer->SetDraw(shown);
  if (!shown) return;
  const double length = frame.length_m(), diameter = frame.pipe_diameter_m;
  if (length != impl_->built_length || diameter != impl_->built_diameter ||
      impl_->aspect != impl_->built_aspect)
    impl_->build(length, diameter, frame.height_m() / 2);
  vtkNew<vtkPoints> points;
  vtkNew<vtkFloatArray> radius;
  vtkNew<vtkUnsignedCharArray> colour;
  radius->SetName("radius");
  colour->SetName("colour");
  colour->SetNumberOfComponents(3);
  for (std::size_t k = 0; k < frame.particles.size(); ++k) {
    const ParticleGlyph& p = frame.particles[k];
    const Rgb c = k < colours.size() ? colours[k] : Rgb{0, 0, 0};
    points->InsertNextPoint(p.x_m, p.y_m, p.z_m);
    radius->InsertNextValue(float(p.radius_m));
    colour->InsertNextTuple3(std::lround(255 * c[0]), std::lround(255 * c[1]), std::lround(255 * c[2]));
  }
  impl_->spheres->SetPoints(points);
  impl_->spheres->GetPointData()->Initialize();
  impl_->spheres->GetPointData()->AddArray(radius);
  impl_->spheres->GetPointData()->AddArray(colour);
  impl_->spheres->Modified();
}

}  // namespace pf::render
