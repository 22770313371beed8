// An example d2k plugin (docs/plugins.md): a module type, a metric and an evaluator, registered
// from the one entry point D2K_PLUGIN defines.
//   solidBar          a link: a solid rectangular bar of the module's material
//   linkCountMetric   the number of link modules in the design, measured once
//   circleEvaluator   a pathEvaluator whose one path is a circle given by centre, radius and
//                     the number of via points, instead of a path file
#include <cmath>

#include "d2k/plugin.h"

namespace {

using V = Eigen::Vector3d;

// ---- solidBar: parameters material, length, width --------------------------------------------

d2k::ModuleGeometry build_solid_bar(const d2k::ModuleInput& in) {
  const d2k::Material& material = in.material(0);
  const double length = in.values[1], width = in.values[2];
  d2k::Part bar;
  bar.name = "bar";
  d2k::Shape s;
  s.kind = d2k::Shape::Kind::Box;
  s.size = V(width / 2, width / 2, length / 2);
  s.pose.translation() = V(0, 0, length / 2);
  bar.shapes.push_back(s);
  const double mass = material.density * width * width * length;
  bar.mass = d2k::transformed(d2k::solid_box(mass, s.size), s.pose);
  d2k::ModuleGeometry g;
  g.parts = {bar};
  // connector 0 at the origin pointing -z, connector 1 at the far end pointing +z
  d2k::Pose down = d2k::Pose::Identity();
  down.linear() = Eigen::Quaterniond::FromTwoVectors(V::UnitZ(), -V::UnitZ()).toRotationMatrix();
  d2k::Pose up = d2k::Pose::Identity();
  up.translation() = V(0, 0, length);
  g.connectors = {{0, down}, {0, up}};
  // a square section bends as a cantilever: I = w^4 / 12
  d2k::Beam beam;
  beam.b = V(0, 0, length);
  beam.youngs_modulus = material.youngs_modulus;
  beam.second_moment = std::pow(width, 4) / 12;
  beam.mass_per_length = mass / length;
  g.beams.push_back(beam);
  return g;
}

d2k::ModuleType solid_bar() {
  d2k::ModuleType t;
  t.name = "solidBar";
  t.family = d2k::ModuleFamily::Link;
  t.summary = "solid square bar of the module's material, connectors at both ends";
  t.params = {{"material", "the bar's material", "", true, d2k::ComponentType::Material},
              {"length", "bar length between the connectors", "m", false, d2k::ComponentType::Material},
              {"width", "side of the square section", "m", false, d2k::ComponentType::Material}};
  t.num_connectors = 2;
  t.build = build_solid_bar;
  return t;
}

// ---- linkCountMetric -------------------------------------------------------------------------

double count_links(const d2k::Design& design, const d2k::Evaluation&) {
  int links = 0;
  for (const d2k::Module& m : design.config.modules) {
    const d2k::ModuleType* t = d2k::find_module_type(m.type);
    if (t && t->family == d2k::ModuleFamily::Link) ++links;
  }
  return links;
}

// ---- circleEvaluator -------------------------------------------------------------------------

std::vector<d2k::ParamSpec> circle_params() {
  std::vector<d2k::ParamSpec> s = d2k::path_evaluator_params();
  const std::vector<d2k::ParamSpec> own = {
      d2k::vector_param("center", "m", "centre of the circle, world frame").require(),
      d2k::real_param("radius", "m", "radius of the circle").require().positive(),
      d2k::int_param("numPoints", "via points around the circle").fallback_to(12).within(3, 1000),
      d2k::quaternion_param("toolOrientation", "the tool's orientation all the way round").fallback_text("1 0 0 0"),
      d2k::real_param("vel", "m/s", "cruise speed").require().positive(),
      d2k::real_param("omega", "rad/s", "cruise angular speed").fallback_to(1.5).positive(),
      d2k::real_param("maxAcc", "m/s^2", "largest acceleration").fallback_to(1.5).positive(),
      d2k::real_param("maxOmegaDot", "rad/s^2", "largest angular acceleration").fallback_to(4).positive(),
      d2k::real_param("tol", "m", "position tolerance at a via point").fallback_to(0.01).positive(),
      d2k::real_param("vTol", "m/s", "speed below which the last point is reached").fallback_to(0.02).positive(),
      d2k::real_param("angleTol", "rad", "orientation tolerance at a via point").fallback_to(0.05).positive(),
  };
  s.insert(s.end(), own.begin(), own.end());
  return s;
}

void read_circle(const d2k::ParamReader& r, d2k::TaskReading& out) {
  d2k::read_path_evaluator(r, out);
  const V center = r.vector("center");
  const double radius = r.real("radius");
  const int n = r.integer("numPoints");
  d2k::TaskPath path;
  path.label = "circle";
  d2k::PathSpec& spec = path.spec;
  spec.vel = r.real("vel");
  spec.omega = r.real("omega");
  spec.max_acc = r.real("maxAcc");
  spec.max_omega_dot = r.real("maxOmegaDot");
  spec.tol = r.real("tol");
  spec.v_tol = r.real("vTol");
  spec.angle_tol = r.real("angleTol");
  const Eigen::Quaterniond q = r.quaternion("toolOrientation");
  // once round, back to the start, stopping there
  for (int k = 0; k <= n; ++k) {
    d2k::ViaPoint p;
    const double a = 2 * M_PI * k / n;
    p.position = center + radius * V(std::cos(a), std::sin(a), 0);
    p.orientation = q;
    p.stop = k == n;
    spec.points.push_back(p);
  }
  try {
    d2k::validate(spec);
  } catch (const std::invalid_argument& e) {
    throw d2k::InputError(r.pfile().value_location(r.context(), "radius"), e.what());
  }
  out.task.paths.push_back(std::move(path));
}

void register_types() {
  d2k::add_module_type(d2k::module_registry(), solid_bar());
  d2k::add_metric("linkCountMetric", "-", "number of link modules in the design", count_links);
  d2k::evaluator_registry().add(
      {"circleEvaluator", "a pathEvaluator whose path is a circle: centre, radius, via points", circle_params(), {}, {}},
      {read_circle});
}

}  // namespace

D2K_PLUGIN(register_types)
