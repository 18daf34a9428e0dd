// The checks that reject a scene before a run can fail in obscure ways.
#include "smps/setup/validate.hpp"

#include "smps/particles/particle_fields.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>
#include <sstream>

namespace smps {

namespace {

std::string number(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

// Collects "field: problem, got value" messages. Comparisons are written so
// that NaN fails every check.
class Problems {
 public:
  void add(const std::string& field, const std::string& what) { list_.push_back(field + ": " + what); }

  void positive(const std::string& field, double v) {
    if (!(v > 0) || !std::isfinite(v)) add(field, "must be > 0, got " + number(v));
  }
  void non_negative(const std::string& field, double v) {
    if (!(v >= 0) || !std::isfinite(v)) add(field, "must be >= 0, got " + number(v));
  }
  void finite(const std::string& field, double v) {
    if (!std::isfinite(v)) add(field, "must be finite, got " + number(v));
  }
  // lo < v <= hi
  void open_closed(const std::string& field, double v, double lo, double hi) {
    if (!(v > lo && v <= hi))
      add(field, "must be in (" + number(lo) + ", " + number(hi) + "], got " + number(v));
  }
  // lo < v < hi
  void open_open(const std::string& field, double v, double lo, double hi) {
    if (!(v > lo && v < hi))
      add(field, "must be in (" + number(lo) + ", " + number(hi) + "), got " + number(v));
  }
  // lo <= v <= hi
  void closed_closed(const std::string& field, double v, double lo, double hi) {
    if (!(v >= lo && v <= hi))
      add(field, "must be in [" + number(lo) + ", " + number(hi) + "], got " + number(v));
  }
  void vector(const std::string& field, const Vec3& v) {
    static const char* axis[] = {".x", ".y", ".z"};
    for (int a = 0; a < 3; ++a) finite(field + axis[a], v[a]);
  }

  std::vector<std::string> take() { return std::move(list_); }

 private:
  std::vector<std::string> list_;
};

const char* axis_name(int a) { return a == 0 ? "x" : a == 1 ? "y" : "z"; }

void check_box(Problems& p, const std::string& field, const BoxSpec& box, int dim, int normal_axis = -1) {
  p.vector(field + ".min", box.min);
  p.vector(field + ".max", box.max);
  for (int a = 0; a < dim; ++a) {
    // A slab may be flat along its normal: its layers are laid behind the face.
    const bool ok = a == normal_axis ? box.max[a] >= box.min[a] : box.max[a] > box.min[a];
    if (!ok)
      p.add(field + ".max." + axis_name(a),
            std::string("must be ") + (a == normal_axis ? ">=" : ">") + " min." + axis_name(a) + " (" +
                number(box.min[a]) + "), got " + number(box.max[a]));
  }
}

int face_axis(Face f) {
  switch (f) {
    case Face::MinusX: case Face::PlusX: return 0;
    case Face::MinusY: case Face::PlusY: return 1;
    case Face::MinusZ: case Face::PlusZ: return 2;
  }
  return 0;
}

void check_kernel(Problems& p, const std::string& field, const KernelSpec& k, double minimum, bool inclusive) {
  const bool ok = std::isfinite(k.radius) && (inclusive ? k.radius >= minimum : k.radius > minimum);
  if (!ok)
    p.add(field + ".radius", std::string("must be ") + (inclusive ? ">= " : "> ") + number(minimum) +
                                 " (in units of l0), got " + number(k.radius));
}

void check_numerics(Problems& p, const NumericsConfig& n) {
  // A density or Laplacian support of at most l0 sees no neighbour on the
  // lattice, so n0 would be zero.
  check_kernel(p, "numerics.density_kernel", n.density_kernel, 1.0, false);
  check_kernel(p, "numerics.laplacian_kernel", n.laplacian_kernel, 1.0, false);
  check_kernel(p, "numerics.gradient_kernel", n.gradient_kernel, 1.0, true);
  if (n.source_density_kernel)
    check_kernel(p, "numerics.source_density_kernel", *n.source_density_kernel, 1.0, false);
  p.open_open("numerics.fallback_det_ratio", n.fallback_det_ratio, 0.0, 1.0);
  p.open_closed("numerics.ppe_relaxation", n.ppe_relaxation, 0.0, 1.0);
  p.non_negative("numerics.mixed_source_gamma", n.mixed_source_gamma);
  p.non_negative("numerics.compressibility", n.compressibility);
  p.non_negative("numerics.shifting_coefficient", n.shifting_coefficient);
  p.open_closed("numerics.shifting_max", n.shifting_max, 0.0, 0.5);
  p.open_closed("numerics.position_correction_relaxation", n.position_correction_relaxation, 0.0, 1.0);
  p.open_closed("numerics.position_correction_max", n.position_correction_max, 0.0, 0.5);
  p.open_open("numerics.surface_beta", n.surface_beta, 0.0, 1.0);
  p.open_closed("numerics.surface_neighbor_ratio", n.surface_neighbor_ratio, 0.0, 1.0);
  p.positive("numerics.surface_centroid_offset", n.surface_centroid_offset);
  p.closed_closed("numerics.spray_neighbor_ratio", n.spray_neighbor_ratio, 0.0, 1.0);
  p.open_open("numerics.collision_distance", n.collision_distance, 0.0, 1.0);
  p.closed_closed("numerics.collision_restitution", n.collision_restitution, 0.0, 1.0);
  p.open_closed("numerics.courant", n.courant, 0.0, 1.0);
  p.positive("numerics.viscous_number", n.viscous_number);
  p.positive("numerics.max_dt", n.max_dt);
  p.positive("numerics.min_dt", n.min_dt);
  if (n.min_dt > 0 && n.max_dt > 0 && n.min_dt > n.max_dt)
    p.add("numerics.min_dt", "must be <= numerics.max_dt (" + number(n.max_dt) + "), got " + number(n.min_dt));
  p.open_open("numerics.solver_tolerance", n.solver_tolerance, 0.0, 1.0);
  if (n.solver_max_iterations < 1)
    p.add("numerics.solver_max_iterations", "must be >= 1, got " + std::to_string(n.solver_max_iterations));
  if (n.reorder_interval < 0)
    p.add("numerics.reorder_interval", "must be >= 0 (0 = never), got " + std::to_string(n.reorder_interval));
  p.non_negative("numerics.neighbor_skin", n.neighbor_skin);
  if (n.threads < 0) p.add("numerics.threads", "must be >= 0 (0 = OpenMP default), got " + std::to_string(n.threads));
}

void check_fluid(Problems& p, const SceneSetup& s) {
  const int d = s.dimension;
  if (s.fluid.empty()) p.add("fluid", "at least one fluid region is required");
  for (std::size_t i = 0; i < s.fluid.size(); ++i) {
    const FluidRegionSpec& f = s.fluid[i];
    const std::string at = "fluid[" + std::to_string(i) + "]";
    if (f.shape == FluidRegionSpec::Shape::Box) {
      check_box(p, at + ".box", f.box, d);
    } else {
      p.vector(at + ".ball.center", f.ball.center);
      p.positive(at + ".ball.radius", f.ball.radius);
    }
    p.vector(at + ".velocity.uniform", f.velocity);
    p.vector(at + ".velocity.origin", f.velocity_origin);
    const std::size_t n = f.velocity_gradient.size();
    if (n != 0 && n != static_cast<std::size_t>(d * d))
      p.add(at + ".velocity.gradient", "must hold 0 or " + std::to_string(d * d) + " values (row-major " +
                                           std::to_string(d) + "x" + std::to_string(d) + "), got " +
                                           std::to_string(n));
    for (std::size_t k = 0; k < n; ++k)
      p.finite(at + ".velocity.gradient[" + std::to_string(k) + "]", f.velocity_gradient[k]);
    p.open_closed(at + ".compression", f.compression, 0.0, 1.5);
  }
}

void check_walls(Problems& p, const SceneSetup& s) {
  const int d = s.dimension;
  for (std::size_t i = 0; i < s.walls.size(); ++i) {
    const WallSpec& w = s.walls[i];
    const std::string at = "walls[" + std::to_string(i) + "]";
    if (w.group.empty()) p.add(at + ".group", "must not be empty");
    if (w.shape == WallSpec::Shape::Tank) {
      check_box(p, at + ".tank", w.box, d);
    } else {
      const int axis = face_axis(w.wet_face);
      if (axis >= d)
        p.add(at + ".wet_face", "a " + std::to_string(d) + "D slab cannot face along z");
      check_box(p, at + ".slab", w.box, d, axis);
    }
    if (w.layers < 1) p.add(at + ".layers", "must be >= 1, got " + std::to_string(w.layers));
    if (w.dummy_layers < 0) p.add(at + ".dummy_layers", "must be >= 0, got " + std::to_string(w.dummy_layers));
    // A fluid particle 0.5 l0 from the wet face must find wall or dummy
    // particles across its whole support, or the wall looks like a free
    // surface and the fluid leaks through it.
    const double support = std::max({s.numerics.density_kernel.radius, s.numerics.laplacian_kernel.radius,
                                     s.numerics.gradient_kernel.radius,
                                     s.numerics.source_density_kernel.value_or(s.numerics.density_kernel).radius});
    const int needed = static_cast<int>(std::ceil(support - 0.5 - 1e-9));
    if (w.layers >= 1 && w.dummy_layers >= 0 && w.layers + w.dummy_layers < needed)
      p.add(at + ".dummy_layers", "layers + dummy_layers = " + std::to_string(w.layers + w.dummy_layers) +
                                      " is too thin for the widest kernel support (" + number(support) +
                                      " l0); use at least " + std::to_string(needed) + " in total");
    p.vector(at + ".velocity", w.velocity);
  }
}

void check_output(Problems& p, const SceneSetup& s) {
  const OutputConfig& o = s.output;
  p.positive("output.end_time", o.end_time);
  p.positive("output.output_interval", o.output_interval);
  const std::vector<std::string> known_fields = particle_field_names(s.dimension);
  for (std::size_t i = 0; i < o.fields.size(); ++i)
    if (std::find(known_fields.begin(), known_fields.end(), o.fields[i]) == known_fields.end())
      p.add("output.fields[" + std::to_string(i) + "]", "unknown frame field \"" + o.fields[i] +
                                                          "\"; expected one of " +
                                                          joined_particle_field_names(s.dimension));

  std::set<std::string> groups, probe_names;
  for (const WallSpec& w : s.walls) groups.insert(w.group);
  for (std::size_t i = 0; i < o.diagnostics.size(); ++i) {
    const DiagnosticSpec& g = o.diagnostics[i];
    const std::string at = "output.diagnostics[" + std::to_string(i) + "]";
    switch (g.kind) {
      case DiagnosticKind::DropletWidth:
        p.positive(at + ".reference_length", g.reference_length);
        p.positive(at + ".reference_speed", g.reference_speed);
        break;
      case DiagnosticKind::ContactWidth:
      case DiagnosticKind::SurgeFront:
        p.positive(at + ".reference_length", g.reference_length);
        break;
      case DiagnosticKind::EllipseAxes:
        break;
      case DiagnosticKind::CenterPressure:
        p.vector(at + ".point", g.point);
        break;
      case DiagnosticKind::WallForce:
        if (!groups.count(g.group))
          p.add(at + ".group", "names no wall group, got \"" + g.group + "\"");
        break;
      case DiagnosticKind::PressureProfileError:
        p.positive(at + ".level", g.level);
        // The vertical is the last axis: y in 2D, z in 3D.
        if (s.gravity[static_cast<std::size_t>(s.dimension - 1)] == 0.0)
          p.add(at + ".kind", s.dimension == 3 ? "PRESSURE_PROFILE_ERROR needs gravity along z"
                                               : "PRESSURE_PROFILE_ERROR needs gravity along y");
        break;
      case DiagnosticKind::PressureProbe: {
        p.vector(at + ".point", g.point);
        const bool plain = !g.name.empty() && std::all_of(g.name.begin(), g.name.end(), [](char ch) {
          return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_';
        });
        if (!plain) p.add(at + ".name", "a probe needs a name of letters, digits and _, got \"" + g.name + "\"");
        else if (!probe_names.insert(g.name).second) p.add(at + ".name", "another probe is named \"" + g.name + "\"");
        break;
      }
    }
  }
}

}  // namespace

std::vector<std::string> validate(const SceneSetup& s) {
  Problems p;
  if (s.dimension != 2 && s.dimension != 3) {
    p.add("dimension", "must be 2 or 3, got " + std::to_string(s.dimension));
    return p.take();  // the other checks assume a supported dimension
  }
  p.positive("spacing", s.spacing);
  p.vector("gravity", s.gravity);
  p.positive("material.density", s.material.density);
  p.non_negative("material.kinematic_viscosity", s.material.kinematic_viscosity);
  check_fluid(p, s);
  check_walls(p, s);
  if (s.domain) check_box(p, "domain", *s.domain, s.dimension);
  p.closed_closed("max_removed_fraction", s.max_removed_fraction, 0.0, 1.0);
  check_numerics(p, s.numerics);
  check_output(p, s);
  return p.take();
}

std::vector<std::string> fixed_field_changes(const SceneSetup& a, const SceneSetup& b) {
  // The particles, their lattice and the kernels' reference sums are built
  // from these once; changing them would mean a new run.
  std::vector<std::string> fields;
  auto fixed = [&](bool same, const char* field) {
    if (!same) fields.push_back(std::string(field) + ": cannot change during a run");
  };
  fixed(a.dimension == b.dimension, "dimension");
  fixed(a.spacing == b.spacing, "spacing");
  fixed(a.material.density == b.material.density, "material.density");
  fixed(a.fluid == b.fluid, "fluid");
  fixed(a.walls == b.walls, "walls");
  fixed(a.domain == b.domain, "domain");
  fixed(a.max_removed_fraction == b.max_removed_fraction, "max_removed_fraction");
  fixed(a.output == b.output, "output");
  fixed(a.numerics.density_kernel == b.numerics.density_kernel, "numerics.density_kernel");
  fixed(a.numerics.laplacian_kernel == b.numerics.laplacian_kernel, "numerics.laplacian_kernel");
  fixed(a.numerics.gradient_kernel == b.numerics.gradient_kernel, "numerics.gradient_kernel");
  fixed(a.numerics.source_density_kernel == b.numerics.source_density_kernel, "numerics.source_density_kernel");
  fixed(a.numerics.neighbor_skin == b.numerics.neighbor_skin, "numerics.neighbor_skin");
  return fields;
}

}  // namespace smps
