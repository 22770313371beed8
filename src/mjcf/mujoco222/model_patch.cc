#include "d2k/mjcf/model_patch.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstring>
#include <memory>
#include <string_view>

#include "d2k/mjcf/mujoco_guard.h"

// This file mirrors what MuJoCo 2.2.2's compiler (src/user/user_model.cc CopyTree and
// user_objects.cc mjCBody/mjCJoint/mjCGeom/mjCSite/mjCActuator::Compile) derives from the
// patchable numbers; tests/mjcf/model_patch_test.cc holds every mjModel field equal to a
// fresh compile's. Another MuJoCo needs that test run again before this is trusted.
static_assert(mjVERSION_HEADER == 222, "model_patch.cc mirrors MuJoCo 2.2.2's compiler: configure with -DD2K_MUJOCO_FUNCTIONS=ON");

namespace d2k {
namespace {

// ---- reading the text ----------------------------------------------------------------------

struct Attribute {
  std::string_view name;
  size_t begin = 0, end = 0;  // the value's characters in the text
};

struct Element {
  std::string_view name;
  std::vector<Attribute> attributes;
  bool closed = false;  // <name ... />
  size_t end = 0;       // one past '>'
};

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

// the opening tag at text[at] == '<'; false when it is not one d2k's writer prints
bool read_element(const std::string& text, size_t at, Element& e) {
  size_t i = at + 1;
  while (i < text.size() && !is_space(text[i]) && text[i] != '/' && text[i] != '>') ++i;
  e.name = std::string_view(text).substr(at + 1, i - at - 1);
  e.attributes.clear();
  while (true) {
    while (i < text.size() && is_space(text[i])) ++i;
    if (i >= text.size()) return false;
    if (text[i] == '>' || text.compare(i, 2, "/>") == 0) {
      e.closed = text[i] == '/';
      e.end = i + (e.closed ? 2 : 1);
      return true;
    }
    const size_t eq = text.find('=', i);
    if (eq == std::string::npos || eq + 1 >= text.size() || text[eq + 1] != '"') return false;
    const size_t close = text.find('"', eq + 2);
    if (close == std::string::npos) return false;
    e.attributes.push_back({std::string_view(text).substr(i, eq - i), eq + 2, close});
    i = close + 1;
  }
}

bool has(const Element& e, std::initializer_list<std::string_view> names) {
  for (const Attribute& a : e.attributes)
    for (std::string_view n : names)
      if (a.name == n) return true;
  return false;
}

std::string_view value(const std::string& text, const Element& e, std::string_view name) {
  for (const Attribute& a : e.attributes)
    if (a.name == name) return std::string_view(text).substr(a.begin, a.end - a.begin);
  return {};
}

struct Rule {
  std::string_view attribute;
  PatchField field;
};

// the patchable attributes of an element in the body tree, actuators or keyframes; empty when
// none (or when it uses a form of a value this file does not derive: then all is skeleton)
std::vector<Rule> rules(const std::string& text, const Element& e, std::string_view section) {
  using F = PatchField;
  static const std::initializer_list<std::string_view> kFrames = {"euler", "axisangle", "xyaxes", "zaxis", "fromto"};
  if (section == "worldbody") {
    if (e.name == "body" && !has(e, kFrames) && !has(e, {"mocap"})) return {{"pos", F::BodyPos}, {"quat", F::BodyQuat}};
    if (e.name == "inertial" && !has(e, kFrames) && !has(e, {"quat", "diaginertia"}))
      return {{"pos", F::InertialPos}, {"mass", F::InertialMass}, {"fullinertia", F::InertialFull}};
    if (e.name == "joint")
      return {{"pos", F::JointPos}, {"axis", F::JointAxis}, {"range", F::JointRange},
              {"damping", F::JointDamping}, {"armature", F::JointArmature}};
    const std::string_view type = value(text, e, "type");
    if (e.name == "geom" && !has(e, kFrames) && !has(e, {"mesh", "hfield"}) && type != "mesh" && type != "hfield")
      return {{"size", F::GeomSize}, {"pos", F::GeomPos}, {"quat", F::GeomQuat}};
    if (e.name == "site" && !has(e, kFrames)) return {{"pos", F::SitePos}, {"quat", F::SiteQuat}};
    return {};
  }
  if (section == "actuator" && (e.name == "motor" || e.name == "general")) {
    std::vector<Rule> r = {{"gear", F::ActuatorGear}, {"ctrlrange", F::ActuatorCtrlRange}, {"forcerange", F::ActuatorForceRange}};
    if (e.name == "general") r.insert(r.end(), {{"gainprm", F::ActuatorGainPrm}, {"biasprm", F::ActuatorBiasPrm}});
    return r;
  }
  if (section == "keyframe" && e.name == "key")
    return {{"time", F::KeyTime}, {"qpos", F::KeyQpos}, {"qvel", F::KeyQvel}, {"ctrl", F::KeyCtrl}};
  return {};
}

// the numbers of one value, appended; false when one is not a finite number
bool read_numbers(std::string_view s, std::vector<double>& out, std::uint32_t& count) {
  bool ok = true;
  count = 0;
  for (size_t i = 0; i < s.size();) {
    while (i < s.size() && is_space(s[i])) ++i;
    if (i >= s.size()) break;
    size_t j = i;
    while (j < s.size() && !is_space(s[j])) ++j;
    double v = 0;
    const auto r = std::from_chars(s.data() + i, s.data() + j, v);
    ok = ok && r.ec == std::errc() && r.ptr == s.data() + j && std::isfinite(v);
    out.push_back(v);
    ++count;
    i = j;
  }
  return ok;
}

// where the scan is: the open elements, the body each open body element is, and counters
struct ScanState {
  std::vector<std::string_view> open;
  std::vector<int> body{0};  // MuJoCo ids of the open bodies; 0, the world, outside them
  std::vector<std::array<int, 3>> children{{0, 0, 0}};  // per body: joints, geoms, sites seen
  int actuators = 0, keys = 0;
  std::string_view section;  // the open top-level section (worldbody, actuator, ...)
};

// the object an element is, counted; -1 for elements that are none
int count_object(ScanState& s, const Element& e, MjcfNumbers& out) {
  if (s.section == "worldbody") {
    if (e.name == "body") {
      const int id = static_cast<int>(s.children.size());
      s.children.push_back({0, 0, 0});
      out.explicit_inertial.push_back(0);
      return id;
    }
    const int b = s.body.back();
    if (e.name == "inertial") {
      out.explicit_inertial[b] = 1;
      return 0;
    }
    if (e.name == "joint" || e.name == "freejoint") return s.children[b][0]++;
    if (e.name == "geom") return s.children[b][1]++;
    if (e.name == "site") return s.children[b][2]++;
    return -1;
  }
  if (s.section == "actuator") return s.actuators++;
  if (s.section == "keyframe" && e.name == "key") {
    out.key_has_qpos.push_back(has(e, {"qpos"}));
    return s.keys++;
  }
  return -1;
}

void open_element(ScanState& s, const Element& e, int object) {
  if (s.open.size() == 1) s.section = e.name;  // a child of <mujoco>
  s.open.push_back(e.name);
  if (s.section == "worldbody" && e.name == "body") s.body.push_back(object);
}

void close_element(ScanState& s) {
  if (s.open.empty()) return;
  if (s.section == "worldbody" && s.open.back() == "body" && s.body.size() > 1) s.body.pop_back();
  s.open.pop_back();
  if (s.open.size() == 1) s.section = {};
}

// one opening tag: its patchable values into out, the rest of it into the skeleton
void scan_element(const std::string& text, const Element& e, ScanState& s, size_t& copied, MjcfNumbers& out) {
  const int object = count_object(s, e, out);
  if (object >= 0) {
    const bool tree = s.section == "worldbody";
    const int body = tree ? (e.name == "body" ? object : s.body.back()) : -1;
    const int index = tree && (e.name == "body" || e.name == "inertial") ? 0 : object;
    for (const Rule& r : rules(text, e, s.section)) {
      for (const Attribute& a : e.attributes) {
        if (a.name != r.attribute) continue;
        PatchValue v{r.field, body, index, static_cast<std::uint32_t>(out.numbers.size()), 0};
        out.finite = read_numbers(std::string_view(text).substr(a.begin, a.end - a.begin), out.numbers, v.count) && out.finite;
        out.values.push_back(v);
        out.skeleton.append(text, copied, a.begin - copied);
        out.skeleton += '#' + std::to_string(v.count);
        copied = a.end;
      }
    }
  }
  if (!e.closed) open_element(s, e, object);
}

}  // namespace

MjcfNumbers read_mjcf_numbers(const std::string& text) {
  MjcfNumbers out;
  out.skeleton.reserve(text.size());
  out.explicit_inertial.push_back(0);  // the world
  ScanState s;
  size_t copied = 0;
  Element e;
  for (size_t i = text.find('<'); i != std::string::npos; i = text.find('<', i + 1)) {
    if (text.compare(i, 4, "<!--") == 0) {
      i = text.find("-->", i);
      if (i == std::string::npos) break;
      continue;
    }
    if (text.compare(i, 2, "<?") == 0 || text.compare(i, 2, "<!") == 0) continue;
    if (text.compare(i, 2, "</") == 0) {
      close_element(s);
      continue;
    }
    if (!read_element(text, i, e)) break;  // not the writer's text: the rest is skeleton
    scan_element(text, e, s, copied, out);
    i = e.end - 1;
  }
  out.skeleton.append(text, copied, std::string::npos);
  return out;
}

namespace {

// ---- writing the model -----------------------------------------------------------------------

constexpr double mjEPS = 1e-14;  // the compiler's own small value (user_util.h), not in the API

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

// the compiler's vector normalization (mjuu_normvec): left alone below mjEPS squared norm
bool normalize(mjtNum* v, int n) {
  double sum = 0;
  for (int i = 0; i < n; ++i) sum += v[i] * v[i];
  if (sum < mjEPS) return false;
  const double norm = std::sqrt(sum);
  for (int i = 0; i < n; ++i) v[i] /= norm;
  return true;
}

void copy(mjtNum* to, const double* from, std::uint32_t n) { std::memcpy(to, from, n * sizeof(double)); }

// principal axes of a full inertia (xx yy zz xy xz yz), as mjCAlternative::Set does; false for
// an eigenvalue below mjEPS (the compiler's "inertia must have positive eigenvalues")
bool principal_inertia(mjModel* m, int body, const double* full) {
  const mjtNum mat[9] = {full[0], full[3], full[4], full[3], full[1], full[5], full[4], full[5], full[2]};
  mjtNum eigval[3], eigvec[9], quat[4];
  mju_eig3(eigval, eigvec, quat, mat);
  mju_copy4(m->body_iquat + 4 * body, quat);
  mju_copy3(m->body_inertia + 3 * body, eigval);
  return eigval[2] >= mjEPS;
}

// the first site of each body (sites are numbered body by body)
std::vector<int> first_sites(const mjModel* m) {
  std::vector<int> first(m->nbody, -1);
  for (int s = m->nsite - 1; s >= 0; --s) first[m->site_bodyid[s]] = s;
  return first;
}

// one patchable value into m; false when the compiler would refuse it
bool write_value(mjModel* m, const PatchValue& v, const double* x, const std::vector<int>& first_site) {
  using F = PatchField;
  const int b = v.body;
  const int jnt = b >= 0 ? m->body_jntadr[b] + v.index : -1, geom = b >= 0 ? m->body_geomadr[b] + v.index : -1;
  const int site = b >= 0 ? first_site[b] + v.index : -1;
  const int dofs = jnt >= 0 && m->jnt_type[jnt] == mjJNT_FREE ? 6 : 1;
  switch (v.field) {
    case F::BodyPos: copy(m->body_pos + 3 * b, x, v.count); return true;
    case F::BodyQuat: copy(m->body_quat + 4 * b, x, v.count); normalize(m->body_quat + 4 * b, 4); return true;
    case F::InertialPos: copy(m->body_ipos + 3 * b, x, v.count); return true;
    case F::InertialMass: m->body_mass[b] = x[0]; return true;
    case F::InertialFull: return principal_inertia(m, b, x);
    case F::JointPos: copy(m->jnt_pos + 3 * jnt, x, v.count); return true;
    case F::JointAxis: copy(m->jnt_axis + 3 * jnt, x, v.count); return normalize(m->jnt_axis + 3 * jnt, 3);
    case F::JointRange: copy(m->jnt_range + 2 * jnt, x, v.count); return true;
    case F::JointDamping:
      for (int k = 0; k < dofs; ++k) m->dof_damping[m->jnt_dofadr[jnt] + k] = x[0];
      return true;
    case F::JointArmature:
      for (int k = 0; k < dofs; ++k) m->dof_armature[m->jnt_dofadr[jnt] + k] = x[0];
      return true;
    case F::GeomSize: copy(m->geom_size + 3 * geom, x, v.count); return true;
    case F::GeomPos: copy(m->geom_pos + 3 * geom, x, v.count); return true;
    case F::GeomQuat: copy(m->geom_quat + 4 * geom, x, v.count); normalize(m->geom_quat + 4 * geom, 4); return true;
    case F::SitePos: copy(m->site_pos + 3 * site, x, v.count); return true;
    case F::SiteQuat: copy(m->site_quat + 4 * site, x, v.count); normalize(m->site_quat + 4 * site, 4); return true;
    case F::ActuatorGear: copy(m->actuator_gear + 6 * v.index, x, v.count); return true;
    case F::ActuatorCtrlRange: copy(m->actuator_ctrlrange + 2 * v.index, x, v.count); return true;
    case F::ActuatorForceRange: copy(m->actuator_forcerange + 2 * v.index, x, v.count); return true;
    case F::ActuatorGainPrm: copy(m->actuator_gainprm + mjNGAIN * v.index, x, v.count); return true;
    case F::ActuatorBiasPrm: copy(m->actuator_biasprm + mjNBIAS * v.index, x, v.count); return true;
    case F::KeyTime: m->key_time[v.index] = x[0]; return true;
    case F::KeyQpos: copy(m->key_qpos + m->nq * v.index, x, v.count); return true;
    case F::KeyQvel: copy(m->key_qvel + m->nv * v.index, x, v.count); return true;
    case F::KeyCtrl: copy(m->key_ctrl + m->nu * v.index, x, v.count); return true;
  }
  return false;
}

// the element counts and number counts the compiler checked for the base hold for these
bool fits(const mjModel* m, const PatchValue& v, const std::vector<int>& first_site) {
  using F = PatchField;
  const std::uint32_t n = v.count;
  if (v.body >= m->nbody) return false;
  switch (v.field) {
    case F::BodyPos: case F::InertialPos: case F::JointPos: case F::JointAxis: case F::GeomPos: case F::SitePos:
      if (n != 3) return false;
      break;
    case F::BodyQuat: case F::GeomQuat: case F::SiteQuat: if (n != 4) return false; break;
    case F::InertialFull: if (n != 6) return false; break;
    case F::JointRange: case F::ActuatorCtrlRange: case F::ActuatorForceRange: if (n != 2) return false; break;
    case F::GeomSize: if (n < 1 || n > 3) return false; break;
    case F::InertialMass: case F::JointDamping: case F::JointArmature: case F::KeyTime: if (n != 1) return false; break;
    case F::ActuatorGear: if (n < 1 || n > 6) return false; break;
    case F::ActuatorGainPrm: case F::ActuatorBiasPrm: if (n < 1 || n > mjNGAIN) return false; break;
    case F::KeyQpos: if (n != static_cast<std::uint32_t>(m->nq)) return false; break;
    case F::KeyQvel: if (n != static_cast<std::uint32_t>(m->nv)) return false; break;
    case F::KeyCtrl: if (n != static_cast<std::uint32_t>(m->nu)) return false; break;
  }
  switch (v.field) {
    case F::JointPos: case F::JointAxis: case F::JointRange: case F::JointDamping: case F::JointArmature:
      return v.index < m->body_jntnum[v.body];
    case F::GeomSize: case F::GeomPos: case F::GeomQuat: return v.index < m->body_geomnum[v.body];
    case F::SitePos: case F::SiteQuat:
      return first_site[v.body] >= 0 && first_site[v.body] + v.index < m->nsite &&
             m->site_bodyid[first_site[v.body] + v.index] == v.body;
    case F::ActuatorGear: case F::ActuatorCtrlRange: case F::ActuatorForceRange: case F::ActuatorGainPrm:
    case F::ActuatorBiasPrm:
      return v.index < m->nu;
    case F::KeyTime: case F::KeyQpos: case F::KeyQvel: case F::KeyCtrl: return v.index < m->nkey;
    default: return true;
  }
}

bool null_pose(const mjtNum* pos, const mjtNum* quat) {
  if (pos && (pos[0] || pos[1] || pos[2])) return false;
  if (quat && (quat[0] != 1 || quat[1] || quat[2] || quat[3])) return false;
  return true;
}

// a body without <inertial> takes its own frame as its inertial frame (mjCBody::Compile), and
// a free joint starts at its body's pose (CopyTree's qpos0)
void derive_frames(mjModel* m, const MjcfNumbers& n) {
  for (int b = 1; b < m->nbody; ++b) {
    if (n.explicit_inertial[b]) continue;
    mju_copy3(m->body_ipos + 3 * b, m->body_pos + 3 * b);
    mju_copy4(m->body_iquat + 4 * b, m->body_quat + 4 * b);
  }
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_type[j] != mjJNT_FREE) continue;
    const int b = m->jnt_bodyid[j], q = m->jnt_qposadr[j];
    mju_copy3(m->qpos0 + q, m->body_pos + 3 * b);
    mju_copy4(m->qpos0 + q + 3, m->body_quat + 4 * b);
    mju_copy(m->qpos_spring + q, m->qpos0 + q, 7);
  }
}

// the compiler's checks on numbers (mass, inertia, limits, sizes): false where it would refuse
bool compiler_accepts(const mjModel* m) {
  for (int b = 1; b < m->nbody; ++b) {
    const mjtNum mass = m->body_mass[b], *I = m->body_inertia + 3 * b;
    if (mass < 0 || I[0] < 0 || I[1] < 0 || I[2] < 0) return false;
    if (I[0] + I[1] < I[2] || I[0] + I[2] < I[1] || I[1] + I[2] < I[0]) return false;
    // a moving body this light is refused unless a static child carries it: let MuJoCo judge
    if (m->body_jntnum[b] > 0 && (mass < mjMINVAL || I[0] < mjMINVAL || I[1] < mjMINVAL || I[2] < mjMINVAL)) return false;
  }
  for (int j = 0; j < m->njnt; ++j)
    if (m->jnt_limited[j] && m->jnt_type[j] != mjJNT_BALL && m->jnt_range[2 * j] >= m->jnt_range[2 * j + 1]) return false;
  for (int g = 0; g < m->ngeom; ++g) {
    const mjtNum* s = m->geom_size + 3 * g;
    const int t = m->geom_type[g];
    const int sizes = t == mjGEOM_SPHERE ? 1 : t == mjGEOM_CAPSULE || t == mjGEOM_CYLINDER ? 2 : t == mjGEOM_BOX || t == mjGEOM_ELLIPSOID ? 3 : 0;
    for (int k = 0; k < sizes; ++k)
      if (s[k] <= 0) return false;
    if (t == mjGEOM_PLANE && s[2] <= 0) return false;
  }
  for (int a = 0; a < m->nu; ++a) {
    if (m->actuator_forcelimited[a] && m->actuator_forcerange[2 * a] >= m->actuator_forcerange[2 * a + 1]) return false;
    if (m->actuator_ctrllimited[a] && m->actuator_ctrlrange[2 * a] >= m->actuator_ctrlrange[2 * a + 1]) return false;
  }
  return true;
}

// bounding-sphere radii of the primitive geoms (mjCGeom::GetRBound)
void derive_rbound(mjModel* m) {
  for (int g = 0; g < m->ngeom; ++g) {
    const mjtNum* s = m->geom_size + 3 * g;
    mjtNum& r = m->geom_rbound[g];
    switch (m->geom_type[g]) {
      case mjGEOM_SPHERE: r = s[0]; break;
      case mjGEOM_CAPSULE: r = s[0] + s[1]; break;
      case mjGEOM_CYLINDER: r = std::sqrt(s[0] * s[0] + s[1] * s[1]); break;
      case mjGEOM_ELLIPSOID: r = std::max(std::max(s[0], s[1]), s[2]); break;
      case mjGEOM_BOX: r = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]); break;
      default: break;  // planes 0; meshes and height fields keep theirs
    }
  }
}

// which frames coincide: 1 with the body frame, 2 with its inertial frame, 0 neither
mjtByte same_frame(const mjModel* m, int body, const mjtNum* pos, const mjtNum* quat) {
  if (null_pose(pos, quat)) return 1;
  const mjtNum *ip = m->body_ipos + 3 * body, *iq = m->body_iquat + 4 * body;
  const bool inertial = pos[0] == ip[0] && pos[1] == ip[1] && pos[2] == ip[2] && quat[0] == iq[0] && quat[1] == iq[1] &&
                        quat[2] == iq[2] && quat[3] == iq[3];
  return inertial ? 2 : 0;
}

// body_sameframe, body_simple, geom and site sameframe and dof_simplenum, as CopyTree sets them
void derive_flags(mjModel* m) {
  for (int i = 0; i < m->nbody; ++i) {
    m->body_sameframe[i] = null_pose(m->body_ipos + 3 * i, m->body_iquat + 4 * i);
    const int j = m->body_parentid[i];
    m->body_simple[i] = m->body_sameframe[i] && (m->body_rootid[i] == i || (m->body_parentid[j] == 0 && m->body_dofnum[j] == 0));
    if (m->body_parentid[i] > 0) m->body_simple[m->body_parentid[i]] = 0;
    bool rotation = false;
    for (int k = 0; k < m->body_jntnum[i]; ++k) {
      const int jnt = m->body_jntadr[i] + k, type = m->jnt_type[jnt];
      const mjtNum* axis = m->jnt_axis + 3 * jnt;
      const bool scalar = type == mjJNT_HINGE || type == mjJNT_SLIDE;
      if (rotation || !null_pose(m->jnt_pos + 3 * jnt, nullptr) || (scalar && (axis[0] != 0) + (axis[1] != 0) + (axis[2] != 0) > 1))
        m->body_simple[i] = 0;
      rotation = rotation || type == mjJNT_BALL || type == mjJNT_HINGE;
    }
  }
  for (int g = 0; g < m->ngeom; ++g)
    m->geom_sameframe[g] = same_frame(m, m->geom_bodyid[g], m->geom_pos + 3 * g, m->geom_quat + 4 * g);
  for (int s = 0; s < m->nsite; ++s)
    m->site_sameframe[s] = same_frame(m, m->site_bodyid[s], m->site_pos + 3 * s, m->site_quat + 4 * s);
  int simple = 0;
  for (int i = m->nv - 1; i >= 0; --i) {
    simple = m->body_simple[m->dof_bodyid[i]] ? simple + 1 : 0;
    m->dof_simplenum[i] = simple;
  }
}

// keyframes: a key without qpos starts at qpos0; quaternions normalized as CopyObjects, then
// Compile (mj_normalizeQuat), do
void derive_keys(mjModel* m, const MjcfNumbers& n) {
  for (int k = 0; k < m->nkey; ++k) {
    mjtNum* qpos = m->key_qpos + k * m->nq;
    if (!n.key_has_qpos[k]) mju_copy(qpos, m->qpos0, m->nq);
    for (int j = 0; j < m->njnt; ++j)
      if (m->jnt_type[j] == mjJNT_BALL || m->jnt_type[j] == mjJNT_FREE)
        mju_normalize4(qpos + m->jnt_qposadr[j] + 3 * (m->jnt_type[j] == mjJNT_FREE));
  }
  for (int k = 0; k < m->nkey; ++k) mj_normalizeQuat(m, m->key_qpos + k * m->nq);
}

}  // namespace

mjModel* patch_model(const mjModel* base, const MjcfNumbers& n) {
  if (!n.finite || static_cast<int>(n.explicit_inertial.size()) != base->nbody ||
      static_cast<int>(n.key_has_qpos.size()) != base->nkey)
    return nullptr;
  const std::vector<int> first_site = first_sites(base);
  for (const PatchValue& v : n.values)
    if (!fits(base, v, first_site)) return nullptr;
  return guarded([&]() -> mjModel* {
    std::unique_ptr<mjModel, ModelDeleter> m(mj_copyModel(nullptr, base));
    if (!m) throw MujocoError("mj_copyModel failed");
    for (const PatchValue& v : n.values)
      if (!write_value(m.get(), v, n.numbers.data() + v.first, first_site)) return nullptr;
    derive_frames(m.get(), n);
    if (!compiler_accepts(m.get())) return nullptr;
    derive_rbound(m.get());
    derive_flags(m.get());
    derive_keys(m.get(), n);
    // what depends on the model at qpos0: subtree masses, invweights, dof_M0, actuator
    // length0 / acc0, the statistics; on fresh data, as the compiler runs it
    std::unique_ptr<mjData, DataDeleter> d(mj_makeData(m.get()));
    if (!d) throw MujocoError("mj_makeData failed");
    mj_setConst(m.get(), d.get());
    return m.release();
  });
}

bool model_patching() { return true; }

}  // namespace d2k
