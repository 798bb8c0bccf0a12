// locosim — reading and validating the locomotive description (see locomotive_description.h).
#include "model/locomotive_description.h"

#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <fstream>
#include <map>
#include <sstream>

#include "core/errors.h"
#include "core/units.h"
#include "io/config_node.h"

namespace locosim {
namespace {

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// True if the symmetric 3×3 matrix is positive definite (leading principal minors > 0).
bool positiveDefinite(const std::array<double, 6>& I) {
  const double xx = I[0], yy = I[1], zz = I[2], xy = I[3], xz = I[4], yz = I[5];
  const double m1 = xx, m2 = xx * yy - xy * xy;
  const double m3 = xx * (yy * zz - yz * yz) - xy * (xy * zz - yz * xz) + xz * (xy * yz - yy * xz);
  return m1 > 0.0 && m2 > 0.0 && m3 > 0.0;
}

struct UrdfBodies {
  std::map<std::string, RigidBodyData> bodies;  // by link name, origins in the root frame
  std::map<std::string, std::string> parent;    // link → parent link
  std::string root;
};

UrdfBodies readUrdf(const std::string& urdf_path) {
  if (!std::filesystem::exists(urdf_path)) throw ConfigError(urdf_path + ": no such URDF file");
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(urdf_path);
  if (!model) throw ConfigError(urdf_path + ": not a valid URDF (urdfdom could not parse it)");
  UrdfBodies out;
  out.root = model->getRoot()->name;
  std::vector<urdf::LinkSharedPtr> links;
  model->getLinks(links);
  for (const auto& link : links) {
    RigidBodyData body;
    body.link = link->name;
    const std::string where = urdf_path + ": link '" + link->name + "'";
    if (!link->inertial) throw ConfigError(where + " has no <inertial>; expected mass and inertia");
    const urdf::Inertial& in = *link->inertial;
    double roll = 0, pitch = 0, yaw = 0;
    in.origin.rotation.getRPY(roll, pitch, yaw);
    if (std::fabs(roll) + std::fabs(pitch) + std::fabs(yaw) > 1e-12)
      throw ConfigError(where + ": inertial origin rpy must be 0 0 0 (give the inertia in the link axes)");
    body.mass_kg = in.mass;
    if (!(std::isfinite(in.mass) && in.mass > 0.0))
      throw ConfigError(where + ": mass = " + std::to_string(in.mass) + "; expected a mass > 0 [kg]");
    body.centre_of_mass = {in.origin.position.x, in.origin.position.y, in.origin.position.z};
    body.inertia = {in.ixx, in.iyy, in.izz, in.ixy, in.ixz, in.iyz};
    if (!positiveDefinite(body.inertia))
      throw ConfigError(where + ": inertia (ixx " + std::to_string(in.ixx) + ", iyy " + std::to_string(in.iyy) +
                        ", izz " + std::to_string(in.izz) + ") is not positive definite");
    out.bodies[link->name] = body;
    if (link->parent_joint) {
      const urdf::Joint& joint = *link->parent_joint;
      joint.parent_to_joint_origin_transform.rotation.getRPY(roll, pitch, yaw);
      if (std::fabs(roll) + std::fabs(pitch) + std::fabs(yaw) > 1e-12)
        throw ConfigError(urdf_path + ": joint '" + joint.name + "': origin rpy must be 0 0 0 (frames stay parallel)");
      out.parent[link->name] = joint.parent_link_name;
      const auto& p = joint.parent_to_joint_origin_transform.position;
      out.bodies[link->name].origin = {p.x, p.y, p.z};  // relative for now
    }
  }
  // Compose joint origins from the root: every link's origin in the root (locomotive) frame.
  std::map<std::string, Point3> absolute;
  std::function<Point3(const std::string&)> place = [&](const std::string& name) -> Point3 {
    const auto known = absolute.find(name);
    if (known != absolute.end()) return known->second;
    Point3 p = out.bodies[name].origin;
    const auto parent = out.parent.find(name);
    if (parent != out.parent.end()) {
      const Point3 base = place(parent->second);
      p = {base.x + p.x, base.y + p.y, base.z + p.z};
    } else {
      p = {};
    }
    return absolute[name] = p;
  };
  for (auto& [name, body] : out.bodies) (void)place(name);
  for (auto& [name, body] : out.bodies) body.origin = absolute[name];
  return out;
}

Point3 plus(const Point3& a, double dx, double dy, double dz) { return {a.x + dx, a.y + dy, a.z + dz}; }

}  // namespace

double LocomotiveDescription::totalMass_kg() const {
  double total = 0.0;
  for (const auto& body : bodies_) total += body.mass_kg;
  return total;
}

std::vector<double> LocomotiveDescription::axleX_m() const {
  std::vector<double> x;
  for (int i = 0; i < kAxles; ++i) x.push_back(bodies_[wheelsetBody(i)].origin.x);
  return x;
}

LocomotiveDescription LocomotiveDescription::load(const std::string& path) {
  LocomotiveDescription d;
  d.path_ = path;
  const ConfigNode root = ConfigNode::loadFile(path);
  d.description_ = root.text("description", "");
  const std::string urdf_name = root.text("urdf");
  const std::string urdf_path = (std::filesystem::path(path).parent_path() / urdf_name).string();
  UrdfBodies urdf = readUrdf(urdf_path);
  auto body = [&](const ConfigNode& node, const std::string& key) -> const RigidBodyData& {
    const std::string link = node.text(key);
    const auto found = urdf.bodies.find(link);
    if (found == urdf.bodies.end()) node.fail(key, "names no link of " + urdf_path);
    return found->second;
  };

  const ConfigNode wheels = root.child("wheels");
  d.wheel_radius_m_ = wheels.number("radius_m", NumberRule::between(0.2, 1.0, "m"));
  d.contact_y_m_ = wheels.number("contact_y_m", NumberRule::between(0.3, 1.0, "m"));

  const ConfigNode contact = root.child("contact");
  d.contact_.stiffness_N_per_m = contact.number("stiffness_N_per_m", NumberRule::between(1e7, 1e11, "N/m"));
  d.contact_.damping_Ns_per_m = contact.number("damping_Ns_per_m", NumberRule::between(0.0, 1e8, "N*s/m"));
  d.contact_.patch.semi_axis_a_m = contact.number("semi_axis_a_m", NumberRule::above(0.0, 0.1, "m"));
  d.contact_.patch.semi_axis_b_m = contact.number("semi_axis_b_m", NumberRule::above(0.0, 0.1, "m"));
  d.contact_.patch.shear_modulus_Pa = contact.number("shear_modulus_Pa", NumberRule::above(0.0, 1e12, "Pa"));
  d.contact_.patch.kalker_c11 = contact.number("kalker_c11", NumberRule::above(0.0, 20.0, "1"));

  // Carbody, bogies (front = larger x) and wheelsets (axle 1 = largest x).
  const ConfigNode secondary = root.child("secondary_suspension");
  const RigidBodyData carbody = body(secondary, "carbody");
  if (carbody.link != urdf.root)
    secondary.fail("carbody", "must be the root link of " + urdf_path + " (the root is '" + urdf.root + "')");
  const ConfigNode primary = root.child("primary_suspension");
  const ConfigNode wheelset_map = primary.child("wheelsets");
  std::map<std::string, std::string> bogie_of;  // wheelset link → bogie link
  for (const std::string& wheelset : wheelset_map.names()) {
    if (!urdf.bodies.count(wheelset)) wheelset_map.fail(wheelset, "names no link of " + urdf_path);
    const std::string bogie = wheelset_map.text(wheelset);
    if (!urdf.bodies.count(bogie)) wheelset_map.fail(wheelset, "names no link of " + urdf_path + " as its bogie");
    bogie_of[wheelset] = bogie;
  }
  std::vector<std::string> bogie_links;
  for (const auto& [w, b] : bogie_of)
    if (std::find(bogie_links.begin(), bogie_links.end(), b) == bogie_links.end()) bogie_links.push_back(b);
  if (bogie_of.size() != kAxles || bogie_links.size() != kBogies)
    throw ConfigError(wheelset_map.where() + ": " + wheelset_map.pathOf("") + " must map 6 wheelsets to 2 bogies (found " +
                      std::to_string(bogie_of.size()) + " wheelsets on " + std::to_string(bogie_links.size()) + " bogies)");
  std::sort(bogie_links.begin(), bogie_links.end(),
            [&](const std::string& a, const std::string& b) { return urdf.bodies[a].origin.x > urdf.bodies[b].origin.x; });
  std::vector<std::string> wheelset_links;
  for (const auto& [w, b] : bogie_of) wheelset_links.push_back(w);
  std::sort(wheelset_links.begin(), wheelset_links.end(),
            [&](const std::string& a, const std::string& b) { return urdf.bodies[a].origin.x > urdf.bodies[b].origin.x; });
  for (int i = 0; i < kAxles; ++i) {
    const int bogie = bogie_of[wheelset_links[i]] == bogie_links[0] ? 0 : 1;
    if (bogie != i / 3)
      throw ConfigError(wheelset_map.where() + ": " + wheelset_map.pathOf(wheelset_links[i]) +
                        ": axle " + std::to_string(i + 1) + " by position must belong to the " +
                        (i / 3 == 0 ? "front" : "rear") + " bogie; expected three wheelsets under each bogie");
    d.bogie_of_axle_[i] = bogie;
  }
  d.bodies_.push_back(carbody);
  for (const auto& b : bogie_links) d.bodies_.push_back(urdf.bodies[b]);
  for (const auto& w : wheelset_links) d.bodies_.push_back(urdf.bodies[w]);
  if (d.bodies_.size() != urdf.bodies.size())
    throw ConfigError(urdf_path + ": has " + std::to_string(urdf.bodies.size()) +
                      " links; expected exactly the carbody, 2 bogies and 6 wheelsets that " + path + " names");

  // Static load path (the URDF geometry is the static equilibrium): carbody on the two bogies
  // by the lever rule, each bogie's load shared equally by its springs (symmetric layout).
  const double W_carbody = carbody.mass_kg * kGravity;
  const double xc = carbody.origin.x + carbody.centre_of_mass.x;
  const double xf = d.bodies_[1].origin.x, xr = d.bodies_[2].origin.x;
  const double bogie_share[2] = {W_carbody * (xc - xr) / (xf - xr), W_carbody * (xf - xc) / (xf - xr)};

  // Secondary suspension: vertical springs with dampers, and shear springs.
  const double k2 = secondary.number("vertical_stiffness_N_per_m", NumberRule::above(0.0, 1e9, "N/m"));
  const double c2 = secondary.number("vertical_damping_Ns_per_m", NumberRule::between(0.0, 1e8, "N*s/m"));
  const double kx2 = secondary.number("longitudinal_stiffness_N_per_m", NumberRule::between(0.0, 1e9, "N/m"));
  const double y2 = secondary.number("spring_y_m", NumberRule::between(0.0, 2.0, "m"));
  const double zc2 = secondary.number("carbody_seat_z_m", NumberRule::between(0.0, 5.0, "m"));
  const double zb2 = secondary.number("bogie_seat_z_m", NumberRule::between(0.0, 5.0, "m"));
  const std::vector<double> spring_x = secondary.numberList("spring_x_m", NumberRule::between(-5.0, 5.0, "m"));
  const std::vector<std::string> secondary_bogies = secondary.textList("bogies");
  for (const std::string& b : secondary_bogies)
    if (std::find(bogie_links.begin(), bogie_links.end(), b) == bogie_links.end())
      secondary.fail("bogies", "names '" + b + "', which is not a bogie of primary_suspension.wheelsets");
  if (secondary_bogies.size() != kBogies) secondary.fail("bogies", "must name both bogies");
  for (int b = 0; b < kBogies; ++b) {
    const Point3 centre = d.bodies_[bogieBody(b)].origin;
    const int springs = static_cast<int>(spring_x.size()) * 2;
    for (double sx : spring_x)
      for (double side : {1.0, -1.0}) {
        const std::string name = "secondary " + bogie_links[b] + (side > 0 ? " left" : " right") + " x" + std::to_string(sx);
        // B = bogie: the compressed spring pushes it down (−z), the carbody up.
        AxialSpringDamper v{name, kCarbody, bogieBody(b), plus(centre, sx, side * y2, zc2), plus(centre, sx, side * y2, zb2),
                            AxialSpringDamper::Axis::Z, k2, c2, -bogie_share[b] / springs};
        d.springs_.push_back(v);
        if (kx2 > 0.0)
          d.springs_.push_back({name + " shear", kCarbody, bogieBody(b), plus(centre, sx, side * y2, zc2),
                                plus(centre, sx, side * y2, zb2), AxialSpringDamper::Axis::X, kx2, 0.0, 0.0});
      }
  }

  // Traction rods at their height, joining the carbody and each bogie along x.
  for (const ConfigNode& rod : root.list("traction_rods")) {
    const RigidBodyData& a = body(rod, "carbody");
    const RigidBodyData& b = body(rod, "bogie");
    if (a.link != carbody.link) rod.fail("carbody", "must be the carbody link '" + carbody.link + "'");
    const auto index = std::find(bogie_links.begin(), bogie_links.end(), b.link);
    if (index == bogie_links.end()) rod.fail("bogie", "is not a bogie of primary_suspension.wheelsets");
    const double height = rod.number("height_m", NumberRule::between(0.0, 3.0, "m"));
    const double k = rod.number("stiffness_N_per_m", NumberRule::above(0.0, 1e10, "N/m"));
    const double c = rod.number("damping_Ns_per_m", NumberRule::between(0.0, 1e9, "N*s/m"));
    const Point3 at{b.origin.x, 0.0, height};
    d.springs_.push_back({"traction rod " + b.link, kCarbody, bogieBody(static_cast<int>(index - bogie_links.begin())), at, at,
                          AxialSpringDamper::Axis::X, k, c, 0.0});
  }

  // Primary suspension: two axleboxes per wheelset, vertical and longitudinal.
  const double k1 = primary.number("vertical_stiffness_N_per_m", NumberRule::above(0.0, 1e9, "N/m"));
  const double c1 = primary.number("vertical_damping_Ns_per_m", NumberRule::between(0.0, 1e8, "N*s/m"));
  const double kx1 = primary.number("longitudinal_stiffness_N_per_m", NumberRule::above(0.0, 1e10, "N/m"));
  const double cx1 = primary.number("longitudinal_damping_Ns_per_m", NumberRule::between(0.0, 1e8, "N*s/m"));
  const double y1 = primary.number("axlebox_y_m", NumberRule::between(0.0, 2.0, "m"));
  for (int i = 0; i < kAxles; ++i) {
    const int b = d.bogie_of_axle_[i];
    const double bogie_load = bogie_share[b] + d.bodies_[bogieBody(b)].mass_kg * kGravity;
    const Point3 axle = d.bodies_[wheelsetBody(i)].origin;
    for (double side : {1.0, -1.0}) {
      const Point3 box = plus(axle, 0.0, side * y1, 0.0);
      const std::string name = "primary axle " + std::to_string(i + 1) + (side > 0 ? " left" : " right");
      // B = wheelset: the compressed axlebox spring pushes it down (−z).
      d.springs_.push_back({name, bogieBody(b), wheelsetBody(i), box, box, AxialSpringDamper::Axis::Z, k1, c1,
                            -bogie_load / (2.0 * 3.0)});
      d.springs_.push_back({name + " guidance", bogieBody(b), wheelsetBody(i), box, box, AxialSpringDamper::Axis::X, kx1,
                            cx1, 0.0});
    }
  }

  // Motors.
  const ConfigNode motors = root.child("motors");
  d.gear_ratio_ = motors.number("gear_ratio", NumberRule::above(0.0, 20.0, "1"));
  const ConfigNode nose = motors.child("nose");
  for (const std::string& link : nose.names()) {
    const auto at = std::find(wheelset_links.begin(), wheelset_links.end(), link);
    if (at == wheelset_links.end()) nose.fail(link, "is not a wheelset of primary_suspension.wheelsets");
    d.motors_[at - wheelset_links.begin()].nose_x_m = nose.number(link, NumberRule::between(-3.0, 3.0, "m"));
  }
  if (nose.names().size() != kAxles) throw ConfigError(nose.where() + ": motors.nose must give all six wheelsets");

  // Coupler.
  const ConfigNode coupler = root.child("coupler");
  if (body(coupler, "body").link != carbody.link) coupler.fail("body", "must be the carbody link '" + carbody.link + "'");
  d.coupler_.point = {coupler.number("x_m", NumberRule::between(-30.0, 0.0, "m")), 0.0,
                      coupler.number("height_m", NumberRule::between(0.3, 2.0, "m"))};
  d.coupler_.stiffness_N_per_m = coupler.number("stiffness_N_per_m", NumberRule::above(0.0, 1e10, "N/m"));
  d.coupler_.damping_Ns_per_m = coupler.number("damping_Ns_per_m", NumberRule::between(0.0, 1e9, "N*s/m"));

  root.rejectUnknownKeys();
  d.text_ = readText(path);
  d.urdf_text_ = readText(urdf_path);
  return d;
}

}  // namespace locosim
