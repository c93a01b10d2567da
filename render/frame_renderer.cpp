// FrameRenderer: VTK pipeline on an external OSMesa context (platform.md recipe), reused per frame.
#include "render/frame_renderer.hpp"

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkAutoInit.h>
#include <vtkCamera.h>
#include <vtkCellData.h>
#include <vtkCellArray.h>
#include <vtkContourFilter.h>
#include <vtkFloatArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGlyph3DMapper.h>
#include <vtkGlyphSource2D.h>
#include <vtkImageData.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRegularPolygonSource.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "render/colour_map.hpp"
#include "render/cross_section_inset.hpp"
#include "render/pipe_perspective.hpp"
#include "render/particle_colouring.hpp"
#include "render/frame_labels.hpp"
#include "render/live_plots.hpp"
#include "render/offscreen_window.hpp"
#include "render/osmesa_context.hpp"
#include "render/plot_history.hpp"
#include "render/trail_history.hpp"

// Register VTK's OpenGL and FreeType object factories (platform.md step 3): without them
// vtkRenderer::New() returns null. Done here, in the one file that is always linked.
VTK_MODULE_INIT(vtkRenderingOpenGL2);
VTK_MODULE_INIT(vtkRenderingFreeType);

namespace pf::render {
namespace {

// Layers in z (camera looks down -z, parallel projection): later ones are drawn on top.
constexpr double kZField = 0.0, kZIso = 0.01, kZArrows = 0.015, kZWall = 0.02, kZTrail = 0.03,
                 kZOutline = 0.04, kZDisk = 0.05;
constexpr int kWallPx = 3;        // wall thickness in pixels
constexpr int kOutlinePx = 1;     // white ring around each disk
constexpr int kDiskSides = 48;

void flat(vtkActor* actor, const Rgb& colour) {
  actor->GetProperty()->SetLighting(false);
  actor->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
}

// A colour bar's title and labels in plain black Arial.
void plain_black_text(vtkScalarBarActor* bar) {
  for (vtkTextProperty* tp : {bar->GetTitleTextProperty(), bar->GetLabelTextProperty()}) {
    tp->SetColor(0, 0, 0);
    tp->SetFontFamilyToArial();
    tp->BoldOff();
    tp->ItalicOff();
    tp->ShadowOff();
  }
}

}  // namespace

struct FrameRenderer::Impl {
  RenderOptions options;
  OsmesaContext context;
  TrailHistory trails;
  PlotHistory history;  // the live plots' curves so far

  vtkNew<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkRenderer> frame_renderer;  // whole frame: background, title, colour bar
  vtkNew<vtkRenderer> pipe_renderer;   // the pipe section, its viewport keeps the aspect
  vtkNew<vtkRenderer> overlay_renderer;  // labels over everything (keeps the colour buffer)
  std::unique_ptr<LivePlots> plots;      // only when a plot or the inset is on
  std::unique_ptr<FrameLabels> labels;   // only when a label (or the inset's line) is on
  std::unique_ptr<CrossSectionInset> section;  // only with options.cross_section_inset
  std::unique_ptr<PipePerspective> perspective;  // only with options.perspective_view
  std::vector<Rgb> particle_rgb;                 // this frame's particle colours, in order

  vtkNew<vtkLookupTable> lut;
  // Speed on the cell centres plus one ghost ring (periodic in x, copied in y), so that the bands
  // cover [0, L] x [0, H] exactly. The plane (bands) and the image (iso-lines) share the array.
  vtkNew<vtkFloatArray> speed;
  vtkNew<vtkPolyData> field_plane;
  vtkNew<vtkImageData> field_image;
  vtkNew<vtkPolyDataMapper> field_mapper;
  vtkNew<vtkActor> field_actor;
  vtkNew<vtkContourFilter> iso_filter;
  vtkNew<vtkPolyDataMapper> iso_mapper;
  vtkNew<vtkActor> iso_actor;

  vtkNew<vtkPlaneSource> wall_bottom, wall_top;
  vtkNew<vtkPolyDataMapper> wall_bottom_mapper, wall_top_mapper;
  vtkNew<vtkActor> wall_bottom_actor, wall_top_actor;

  vtkNew<vtkPolyData> particles;  // points + "radius", "outline_radius", "colour"
  vtkNew<vtkRegularPolygonSource> disk;
  vtkNew<vtkGlyph3DMapper> disk_mapper, outline_mapper;
  vtkNew<vtkActor> disk_actor, outline_actor;

  vtkNew<vtkPolyData> trail_lines;
  vtkNew<vtkPolyDataMapper> trail_mapper;
  vtkNew<vtkActor> trail_actor;

  vtkNew<vtkPolyData> arrows;  // strided cell centres + "velocity"
  vtkNew<vtkGlyphSource2D> arrow_source;
  vtkNew<vtkGlyph3DMapper> arrow_mapper;
  vtkNew<vtkActor> arrow_actor;

  vtkNew<vtkScalarBarActor> colour_bar;
  vtkNew<vtkTextActor> title;
  ParticleColours particle_colours;
  // The key of a continuous particle colouring (size, velocity), left of the velocity bar.
  vtkNew<vtkLookupTable> particle_lut;
  vtkNew<vtkScalarBarActor> particle_bar;

  int grid_nx = -1, grid_ny = -1;
  double grid_dx = -1;
  double pixels_per_m = 1;
  double built_range_min = NAN, built_range_max = NAN;

  explicit Impl(RenderOptions opts)
      : options(std::move(opts)), context(options.width, options.frame_height()),
        trails(options.trail_seconds),
        particle_colours(options.particle_colouring, options.particle_colour_map) {
    if (options.width < 16 || options.height < 16) {
      throw std::invalid_argument("RenderOptions: width and height must be at least 16 pixels");
    }
    if (options.any_plot() && options.plot_height < 64) {
      throw std::invalid_argument("RenderOptions: plot_height must be at least 64 pixels");
    }
    if (options.perspective_view && options.perspective_height < 64)
      throw std::invalid_argument("RenderOptions: perspective_height must be at least 64 pixels");
    if (options.contour_levels < 2) {
      throw std::invalid_argument("RenderOptions: contour_levels must be at least 2");
    }
    sample_colour_map(options.colour_map, 0);  // throws on an unknown name

    configure_offscreen_window(window, options.width, options.frame_height());
    window->SetNumberOfLayers(1);
    window->AddRenderer(frame_renderer);
    window->AddRenderer(pipe_renderer);
    frame_renderer->SetBackground(1, 1, 1);
    pipe_renderer->SetBackground(1, 1, 1);

    lut->SetNumberOfTableValues(options.contour_levels);
    for (int k = 0; k < options.contour_levels; ++k) {
      const Rgb c = sample_colour_map(options.colour_map, (k + 0.5) / options.contour_levels);
      lut->SetTableValue(k, c[0], c[1], c[2], 1.0);
    }
    lut->SetTableRange(0, 1);

    speed->SetName("speed");
    field_mapper->SetInputData(field_plane);
    field_mapper->SetLookupTable(lut);
    field_mapper->SetScalarModeToUsePointData();
    field_mapper->UseLookupTableScalarRangeOn();
    // Interpolating the speed before the colour lookup gives sharp band boundaries inside cells
    // (a 1-D colour texture, nearest sampling): the same picture as vtkBandedPolyDataContourFilter
    // at a fraction of its cost, since no band polygons are rebuilt per frame.
    field_mapper->InterpolateScalarsBeforeMappingOn();
    field_actor->SetMapper(field_mapper);
    field_actor->GetProperty()->SetLighting(false);
    field_actor->SetPosition(0, 0, kZField);
    pipe_renderer->AddActor(field_actor);

    iso_filter->SetInputData(field_image);
    iso_filter->ComputeScalarsOff();
    iso_filter->ComputeNormalsOff();
    iso_mapper->SetInputConnection(iso_filter->GetOutputPort());
    iso_mapper->ScalarVisibilityOff();
    iso_actor->SetMapper(iso_mapper);
    flat(iso_actor, {0.15, 0.15, 0.15});
    iso_actor->GetProperty()->SetOpacity(0.6);
    iso_actor->SetPosition(0, 0, kZIso);
    iso_actor->SetVisibility(options.isolines);
    pipe_renderer->AddActor(iso_actor);

    for (auto [src, mapper, actor] :
         {std::tuple{wall_bottom.Get(), wall_bottom_mapper.Get(), wall_bottom_actor.Get()},
          std::tuple{wall_top.Get(), wall_top_mapper.Get(), wall_top_actor.Get()}}) {
      mapper->SetInputConnection(src->GetOutputPort());
      mapper->ScalarVisibilityOff();
      actor->SetMapper(mapper);
      flat(actor, {0.25, 0.25, 0.25});
      pipe_renderer->AddActor(actor);
    }

    disk->SetNumberOfSides(kDiskSides);
    disk->SetRadius(1.0);
    disk->GeneratePolygonOn();
    disk->GeneratePolylineOff();
    for (auto [mapper, actor, scale] : {std::tuple{disk_mapper.Get(), disk_actor.Get(), "radius"},
                                        std::tuple{outline_mapper.Get(), outline_actor.Get(),
                                                   "outline_radius"}}) {
      mapper->SetInputData(particles);
      mapper->SetSourceConnection(disk->GetOutputPort());
      mapper->SetScaleArray(scale);
      mapper->SetScaleModeToScaleByMagnitude();
      mapper->ScalingOn();
      mapper->OrientOff();
      actor->SetMapper(mapper);
      actor->GetProperty()->SetLighting(false);
      pipe_renderer->AddActor(actor);
    }
    disk_mapper->SetScalarModeToUsePointFieldData();
    disk_mapper->SelectColorArray("colour");
    disk_mapper->SetColorModeToDirectScalars();
    disk_mapper->ScalarVisibilityOn();
    outline_mapper->ScalarVisibilityOff();
    flat(outline_actor, {1, 1, 1});
    outline_actor->SetVisibility(options.particle_outline);

    trail_mapper->SetInputData(trail_lines);
    trail_mapper->SetScalarModeToUseCellData();
    trail_mapper->SetColorModeToDirectScalars();
    trail_actor->SetMapper(trail_mapper);
    trail_actor->GetProperty()->SetLighting(false);
    trail_actor->GetProperty()->SetLineWidth(2);
    trail_actor->SetPosition(0, 0, kZTrail);
    trail_actor->SetVisibility(options.trail_seconds > 0);
    pipe_renderer->AddActor(trail_actor);

    arrow_source->SetGlyphTypeToArrow();
    arrow_source->FilledOff();
    arrow_source->SetCenter(0.5, 0, 0);  // tail at the cell centre
    arrow_mapper->SetInputData(arrows);
    arrow_mapper->SetSourceConnection(arrow_source->GetOutputPort());
    arrow_mapper->SetOrientationArray("velocity");
    arrow_mapper->SetOrientationModeToDirection();
    arrow_mapper->SetScaleArray("velocity");
    arrow_mapper->SetScaleModeToScaleByMagnitude();
    arrow_mapper->ScalarVisibilityOff();
    arrow_actor->SetMapper(arrow_mapper);
    flat(arrow_actor, {0, 0, 0});
    arrow_actor->SetPosition(0, 0, kZArrows);
    arrow_actor->SetVisibility(options.velocity_vectors && options.vector_stride > 0);
    pipe_renderer->AddActor(arrow_actor);

    colour_bar->SetLookupTable(lut);
    colour_bar->SetTitle("m/s");
    colour_bar->SetNumberOfLabels(6);
    colour_bar->SetLabelFormat("%.2f");
    colour_bar->UnconstrainedFontSizeOn();
    colour_bar->SetMaximumNumberOfColors(options.contour_levels);
    colour_bar->SetDrawTickLabels(true);
    plain_black_text(colour_bar);
    colour_bar->SetVisibility(options.colour_bar);
    frame_renderer->AddActor2D(colour_bar);
    configure_particle_bar();

    title->GetTextProperty()->SetColor(0, 0, 0);
    title->GetTextProperty()->SetFontFamilyToArial();
    title->GetTextProperty()->ShadowOff();
    title->SetVisibility(options.title);
    frame_renderer->AddActor2D(title);

    if (options.any_plot()) plots = std::make_unique<LivePlots>(options, frame_renderer);
    if (options.cross_section_inset) section = std::make_unique<CrossSectionInset>(window, lut);
    if (options.perspective_view) perspective = std::make_unique<PipePerspective>(window);
    if (options.bead_numbers || options.saltation_markers || options.scale_bar ||
        options.time_label || options.profile_inset) {
      overlay_renderer->SetPreserveColorBuffer(1);  // drawn over the frame, not instead of it
      overlay_renderer->InteractiveOff();
      window->AddRenderer(overlay_renderer);
      labels = std::make_unique<FrameLabels>(options, overlay_renderer);
    }
    layout();
  }

  bool has_particle_bar() const {
    return options.colour_bar && particle_colours.key().has_value();
  }

  void configure_particle_bar() {
    constexpr int kColours = 64;
    particle_lut->SetNumberOfTableValues(kColours);
    for (int k = 0; k < kColours; ++k) {
      const Rgb c = sample_colour_map(options.particle_colour_map, (k + 0.5) / kColours);
      particle_lut->SetTableValue(k, c[0], c[1], c[2], 1.0);
    }
    particle_bar->SetLookupTable(particle_lut);
    particle_bar->SetNumberOfLabels(5);
    particle_bar->UnconstrainedFontSizeOn();
    particle_bar->SetDrawTickLabels(true);
    plain_black_text(particle_bar);
    particle_bar->SetVisibility(has_particle_bar());
    frame_renderer->AddActor2D(particle_bar);
  }

  void update_particle_bar() {
    if (!has_particle_bar()) return;
    const ParticleColourKey key = *particle_colours.key();
    particle_lut->SetTableRange(key.lo, key.hi > key.lo ? key.hi : key.lo + 1e-9);
    particle_bar->SetTitle(key.title.c_str());
    particle_bar->SetLabelFormat(key.hi - key.lo >= 10 ? "%.0f" : "%.1f");
  }

  ~Impl() { context.make_current(); }  // VTK releases its GL objects in the member destructors

  // Screen layout: title strip on top, colour bar on the right, pipe (aspect kept) in the rest
  // of the top `height` pixels; the plot strip, when on, below them.
  void layout() {
    const int w = options.width, h = options.height;
    strip_px = options.plot_strip_height() + options.perspective_strip_height();
    const double total = options.frame_height();
    const int title_px = options.title ? std::clamp(h / 10, 14, 40) : 0;
    const int bar_px = options.colour_bar ? std::clamp(w / 14, 60, 140) : 0;
    const int particle_bar_px = has_particle_bar() ? bar_px : 0;
    title->GetTextProperty()->SetFontSize(std::max(10, int(title_px * 0.7)));
    title->SetDisplayPosition(8, strip_px + h - title_px + std::max(1, title_px / 7));
    const int label_px = std::clamp(h / 22, 9, 18);
    colour_bar->GetLabelTextProperty()->SetFontSize(label_px);
    colour_bar->GetTitleTextProperty()->SetFontSize(label_px + 2);
    colour_bar->SetPosition(double(w - bar_px + 4) / w, (strip_px + 0.04 * h) / total);
    colour_bar->SetPosition2(double(bar_px - 8) / w, (h - title_px - 0.06 * h) / total);
    colour_bar->SetBarRatio(0.3);
    particle_bar->GetLabelTextProperty()->SetFontSize(label_px);
    particle_bar->GetTitleTextProperty()->SetFontSize(label_px + 2);
    particle_bar->SetPosition(double(w - bar_px - particle_bar_px + 4) / w, (strip_px + 0.04 * h) / total);
    particle_bar->SetPosition2(double(particle_bar_px - 8) / w, (h - title_px - 0.06 * h) / total);
    particle_bar->SetBarRatio(0.3);
    avail_h = h - title_px;
    // The cross-section's square, between the pipe and the colour bars.
    const int section_px = options.cross_section_inset ? avail_h : 0;
    avail_w = w - bar_px - particle_bar_px - section_px - 4;
    if (section)
      section->place(double(avail_w) / w, strip_px / total, double(avail_w + section_px) / w,
                     (strip_px + avail_h) / total, label_px);
    if (perspective)
      perspective->place(0, options.plot_strip_height() / total,
                         double(avail_w + section_px) / w, strip_px / total);
  }
  int avail_w = 0, avail_h = 0, strip_px = 0;
  double pipe_x0_px = 0, pipe_y0_px = 0;  // where (0, 0) m lands, OpenGL pixels from bottom-left

  void place_pipe(const FrameData& f) {
    const double L = f.length_m(), H = f.height_m();
    pixels_per_m = std::min(double(avail_w - 4) / L, double(avail_h - 2 * kWallPx - 4) / H);
    const double pw = L * pixels_per_m, ph = H * pixels_per_m + 2 * kWallPx;
    const double x0 = 2 + (avail_w - 4 - pw) / 2, y0 = strip_px + (avail_h - ph) / 2;
    const double W = options.width, Hh = options.frame_height();
    pipe_renderer->SetViewport(x0 / W, y0 / Hh, (x0 + pw) / W, (y0 + ph) / Hh);
    pipe_x0_px = x0;
    pipe_y0_px = y0 + kWallPx;
    const double wall_m = kWallPx / pixels_per_m;
    vtkCamera* cam = pipe_renderer->GetActiveCamera();
    cam->ParallelProjectionOn();
    cam->SetFocalPoint(L / 2, H / 2, 0);
    cam->SetPosition(L / 2, H / 2, 1);
    cam->SetViewUp(0, 1, 0);
    cam->SetParallelScale(H / 2 + wall_m);
    cam->SetClippingRange(0.5, 1.5);
    wall_bottom->SetOrigin(-L, -wall_m, kZWall);
    wall_bottom->SetPoint1(2 * L, -wall_m, kZWall);
    wall_bottom->SetPoint2(-L, 0, kZWall);
    wall_top->SetOrigin(-L, H, kZWall);
    wall_top->SetPoint1(2 * L, H, kZWall);
    wall_top->SetPoint2(-L, H + wall_m, kZWall);
  }

  void build_grid(const FrameData& f) {
    const int gx = f.nx + 2, gy = f.ny + 2;
    vtkNew<vtkPlaneSource> plane;
    plane->SetOrigin(-0.5 * f.dx_m, -0.5 * f.dx_m, 0);
    plane->SetPoint1((f.nx + 0.5) * f.dx_m, -0.5 * f.dx_m, 0);
    plane->SetPoint2(-0.5 * f.dx_m, (f.ny + 0.5) * f.dx_m, 0);
    plane->SetResolution(gx - 1, gy - 1);  // points ordered x fastest, like the image below
    plane->Update();
    field_plane->ShallowCopy(plane->GetOutput());
    field_plane->GetPointData()->Initialize();
    speed->SetNumberOfTuples(vtkIdType(gx) * gy);
    field_plane->GetPointData()->SetScalars(speed);
    field_image->SetDimensions(gx, gy, 1);
    field_image->SetOrigin(-0.5 * f.dx_m, -0.5 * f.dx_m, 0);
    field_image->SetSpacing(f.dx_m, f.dx_m, 1);
    field_image->GetPointData()->SetScalars(speed);

    const int stride = std::max(1, options.vector_stride);
    vtkNew<vtkPoints> pts;
    for (int j = stride / 2; j < f.ny; j += stride) {
      for (int i = stride / 2; i < f.nx; i += stride) {
        pts->InsertNextPoint((i + 0.5) * f.dx_m, (j + 0.5) * f.dx_m, 0);
      }
    }
    vtkNew<vtkFloatArray> vel;
    vel->SetName("velocity");
    vel->SetNumberOfComponents(3);
    vel->SetNumberOfTuples(pts->GetNumberOfPoints());
    arrows->SetPoints(pts);
    arrows->GetPointData()->Initialize();
    arrows->GetPointData()->AddArray(vel);
    grid_nx = f.nx;
    grid_ny = f.ny;
    grid_dx = f.dx_m;
    place_pipe(f);
  }

  std::pair<double, double> range(const FrameData& f) const {
    if (options.auto_range) {
      double lo = INFINITY, hi = -INFINITY;
      for (std::size_t n = 0; n < f.ux_m_s.size(); ++n) {
        const double s = std::hypot(f.ux_m_s[n], f.uy_m_s[n]);
        lo = std::min(lo, s);
        hi = std::max(hi, s);
      }
      if (!(hi > lo)) return {0.0, std::max(hi, 1e-9) * 1.0 + 1e-9};
      return {lo, hi};
    }
    double hi = options.velocity_max_m_s > 0 ? options.velocity_max_m_s
                                             : options.velocity_max_factor * f.flow_velocity_m_s;
    if (!(hi > 0)) {  // no nominal velocity: fall back to the frame's maximum
      for (std::size_t n = 0; n < f.ux_m_s.size(); ++n) hi = std::max(hi, std::hypot(f.ux_m_s[n], f.uy_m_s[n]));
      if (!(hi > 0)) hi = 1;
    }
    return {0.0, hi};
  }

  void update_field(const FrameData& f) {
    const int nx = f.nx, ny = f.ny, gx = nx + 2;
    float* s = speed->GetPointer(0);
    for (int gj = 0; gj < ny + 2; ++gj) {
      const int j = std::clamp(gj - 1, 0, ny - 1);
      const double* ux = f.ux_m_s.data() + std::size_t(j) * nx;
      const double* uy = f.uy_m_s.data() + std::size_t(j) * nx;
      float* row = s + std::size_t(gj) * gx;
      for (int i = 0; i < nx; ++i) row[i + 1] = float(std::sqrt(ux[i] * ux[i] + uy[i] * uy[i]));
      row[0] = row[nx];
      row[nx + 1] = row[1];
    }
    speed->Modified();
    field_image->Modified();

    const auto [lo, hi] = range(f);
    if (lo != built_range_min || hi != built_range_max) {
      lut->SetTableRange(lo, hi);
      built_range_min = lo;
      built_range_max = hi;
      iso_filter->SetNumberOfContours(options.contour_levels - 1);
      for (int k = 1; k < options.contour_levels; ++k) {
        iso_filter->SetValue(k - 1, lo + (hi - lo) * k / options.contour_levels);
      }
    }

    if (arrow_actor->GetVisibility()) {
      const int stride = std::max(1, options.vector_stride);
      vtkFloatArray* vel = vtkFloatArray::SafeDownCast(arrows->GetPointData()->GetArray("velocity"));
      vtkIdType n = 0;
      for (int j = stride / 2; j < ny; j += stride) {
        for (int i = stride / 2; i < nx; i += stride) {
          const std::size_t c = std::size_t(j) * nx + i;
          vel->SetTuple3(n++, f.ux_m_s[c], f.uy_m_s[c], 0);
        }
      }
      vel->Modified();
      arrows->Modified();
      // An arrow of speed hi spans 0.9 of the stride.
      arrow_mapper->SetScaleFactor(0.9 * stride * f.dx_m / std::max(hi, 1e-12));
    }
  }

  void update_particles(const FrameData& f) {
    const double L = f.length_m();
    vtkNew<vtkPoints> pts;
    vtkNew<vtkFloatArray> radius, outline;
    vtkNew<vtkUnsignedCharArray> colour;
    radius->SetName("radius");
    outline->SetName("outline_radius");
    colour->SetName("colour");
    colour->SetNumberOfComponents(3);
    const double ring_m = kOutlinePx / pixels_per_m;
    // A 3D frame projects spheres in front of and behind the plane onto it: the nearer one
    // (larger z_m) must cover the farther one and its ring, whatever order they come in. Each
    // distinct z_m gets its own depth level between the outline and disk layers, the disk half a
    // level above its own ring; particles at the same z_m (every 2D disk) share one level, so a
    // 2D frame draws as before.
    std::vector<double> depths;
    depths.reserve(f.particles.size());
    for (const ParticleGlyph& p : f.particles) depths.push_back(p.z_m);
    std::ranges::sort(depths);
    depths.erase(std::unique(depths.begin(), depths.end()), depths.end());
    const double level = (kZDisk - kZOutline) / static_cast<double>(depths.size() + 1);
    const auto depth_of = [&](double z_m) {
      return level * static_cast<double>(std::ranges::lower_bound(depths, z_m) - depths.begin());
    };
    double z = 0;
    auto add = [&](double x, double y, double r, const Rgb& c) {
      pts->InsertNextPoint(x, y, z);
      radius->InsertNextValue(float(r));
      outline->InsertNextValue(float(r + ring_m));
      colour->InsertNextTuple3(std::lround(255 * c[0]), std::lround(255 * c[1]), std::lround(255 * c[2]));
    };
    particle_colours.prepare(f, range(f).second);
    update_particle_bar();
    particle_rgb.clear();
    for (const ParticleGlyph& p : f.particles) {
      const Rgb c = particle_colours.colour(p);
      particle_rgb.push_back(c);
      z = depth_of(p.z_m);
      add(p.x_m, p.y_m, p.radius_m, c);
      // Periodic images of disks that cross the seam at x = 0 or x = L.
      if (p.x_m - p.radius_m - ring_m < 0) add(p.x_m + L, p.y_m, p.radius_m, c);
      if (p.x_m + p.radius_m + ring_m > L) add(p.x_m - L, p.y_m, p.radius_m, c);
    }
    particles->SetPoints(pts);
    particles->GetPointData()->Initialize();
    particles->GetPointData()->AddArray(radius);
    particles->GetPointData()->AddArray(outline);
    particles->GetPointData()->AddArray(colour);
    particles->Modified();
    disk_actor->SetPosition(0, 0, kZOutline + 0.5 * level);
    outline_actor->SetPosition(0, 0, kZOutline);
    const bool any = pts->GetNumberOfPoints() > 0;
    disk_actor->SetVisibility(any);
    outline_actor->SetVisibility(any && options.particle_outline);
  }

  void update_trails(const FrameData& f) {
    if (options.trail_seconds <= 0) return;
    trails.record(f);
    const double L = f.length_m();
    vtkNew<vtkPoints> pts;
    vtkNew<vtkCellArray> lines;
    vtkNew<vtkUnsignedCharArray> colour;
    colour->SetNumberOfComponents(3);
    for (const TrailHistory::Trail& t : trails.trails()) {
      if (t.points.size() < 2) continue;
      double xmin = INFINITY, xmax = -INFINITY;
      for (const auto& p : t.points) {
        xmin = std::min(xmin, p.x_m);
        xmax = std::max(xmax, p.x_m);
      }
      // Draw the unwrapped path at every shift by a multiple of L that overlaps [0, L]; the pipe
      // viewport clips the rest, so a trail crossing the seam continues on the other side.
      const Rgb c = saltation_colour(t.saltation_order);
      for (long k = long(std::floor(-xmax / L)); k <= long(std::ceil((L - xmin) / L)); ++k) {
        const double shift = k * L;
        if (xmax + shift < 0 || xmin + shift > L) continue;
        lines->InsertNextCell(vtkIdType(t.points.size()));
        for (const auto& p : t.points) lines->InsertCellPoint(pts->InsertNextPoint(p.x_m + shift, p.y_m, 0));
        colour->InsertNextTuple3(std::lround(255 * c[0]), std::lround(255 * c[1]), std::lround(255 * c[2]));
      }
    }
    trail_lines->SetPoints(pts);
    trail_lines->SetLines(lines);
    trail_lines->GetCellData()->SetScalars(colour);
    trail_lines->Modified();
    trail_actor->SetVisibility(lines->GetNumberOfCells() > 0);
  }

  Image render(const FrameData& f) {
    if (f.nx < 1 || f.ny < 1 || !(f.dx_m > 0)) {
      throw std::invalid_argument("FrameData: nx, ny must be positive and dx_m > 0");
    }
    const std::size_t cells = std::size_t(f.nx) * f.ny;
    if (f.ux_m_s.size() != cells || f.uy_m_s.size() != cells) {
      throw std::invalid_argument("FrameData: ux_m_s and uy_m_s must have nx*ny = " +
                                  std::to_string(cells) + " values");
    }
    context.make_current();
    if (f.nx != grid_nx || f.ny != grid_ny || f.dx_m != grid_dx) build_grid(f);
    update_field(f);
    update_particles(f);
    update_trails(f);
    if (section) section->update(f);
    if (perspective) perspective->update(f, particle_rgb);
    if (plots || labels) history.record(f);
    if (plots) plots->update(history, f, range(f).second);
    if (labels) labels->update(f, {pipe_x0_px, pipe_y0_px, pixels_per_m});
    if (options.title) {
      char text[512];
      std::snprintf(text, sizeof text, "%s \xE2\x80\x94 t = %.3f s \xE2\x80\x94 V = %.1f m/s",
                    f.scene_name.c_str(), f.time_s, f.flow_velocity_m_s);
      title->SetInput(text);
    }
    window->Render();
    return read_back(window, options.width, options.frame_height());
  }
};

FrameRenderer::FrameRenderer(RenderOptions options)
    : impl_(std::make_unique<Impl>(std::move(options))) {}
FrameRenderer::~FrameRenderer() = default;
FrameRenderer::FrameRenderer(FrameRenderer&&) noexcept = default;
FrameRenderer& FrameRenderer::operator=(FrameRenderer&&) noexcept = default;

Image FrameRenderer::render(const FrameData& frame) { return impl_->render(frame); }
std::pair<double, double> FrameRenderer::velocity_range(const FrameData& frame) const {
  return impl_->range(frame);
}
const RenderOptions& FrameRenderer::options() const { return impl_->options; }
void FrameRenderer::clear_trails() {
  impl_->trails.clear();
  impl_->history.clear();
}
std::array<double, 2> FrameRenderer::to_pixel(double x_m, double y_m) const {
  return {impl_->pipe_x0_px + x_m * impl_->pixels_per_m,
          impl_->options.frame_height() - (impl_->pipe_y0_px + y_m * impl_->pixels_per_m)};
}

}  // namespace pf::render
