// SPDX-License-Identifier: BSD-3-Clause
// Cross-check against MuJoCo 2.2's collision on tiny MJCF scenes: the geoms' world poses are taken
// from mj_forward and given to a CollisionWorld; count, depth and normal must agree. MuJoCo's
// signs: mjContact.dist < 0 is penetration, frame[0..2] the normal from geom1 to geom2.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <string>

#include "sinew/contact/collision.hpp"

using namespace sinew;
using namespace sinew::contact;

namespace {

struct MjScene {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  static MjScene file(const std::string& path) {
    MjScene s;
    char err[1000] = "";
    s.m = mj_loadXML(path.c_str(), nullptr, err, sizeof err);
    EXPECT_NE(s.m, nullptr) << err;
    if (s.m) s.d = mj_makeData(s.m), mj_forward(s.m, s.d);
    return s;
  }
  MjScene() = default;
  MjScene(MjScene&& o) noexcept : m(o.m), d(o.d) { o.m = nullptr, o.d = nullptr; }
  explicit MjScene(const std::string& xml) {
    char name[] = "/tmp/sinew_collision_XXXXXX.xml";
    const int fd = mkstemps(name, 4);
    EXPECT_GE(fd, 0);
    close(fd);
    std::ofstream(name) << xml;
    char err[1000] = "";
    m = mj_loadXML(name, nullptr, err, sizeof err);
    std::remove(name);
    EXPECT_NE(m, nullptr) << err;
    if (m) d = mj_makeData(m), mj_forward(m, d);
  }
  ~MjScene() {
    if (d) mj_deleteData(d);
    if (m) mj_deleteModel(m);
  }
};

// The same geoms in sinew on MuJoCo's bodies (body i = sinew body i at MuJoCo's xpos / xmat, each
// geom at its pose in its body), MuJoCo's parent-child filter as excluded body pairs, its <exclude>
// pairs, contype / conaffinity and margins; returns the contacts.
std::vector<ContactPoint> sinew_contacts(const MjScene& s) {
  const mjModel* m = s.m;
  const mjData* d = s.d;
  auto pose = [](const double* pos, const double* mat) {
    Matrix3 R;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) R(r, c) = mat[3 * r + c];
    return SE3(R, Vector3(pos[0], pos[1], pos[2]));
  };
  std::vector<SE3> oMi;
  for (int b = 0; b < m->nbody; ++b) oMi.push_back(pose(d->xpos + 3 * b, d->xmat + 9 * b));
  std::vector<Geom> geoms;
  for (int i = 0; i < m->ngeom; ++i) {
    Geom g;
    switch (m->geom_type[i]) {
      case mjGEOM_PLANE: g.shape = Shape::Plane; break;
      case mjGEOM_SPHERE: g.shape = Shape::Sphere; break;
      case mjGEOM_CAPSULE: g.shape = Shape::Capsule; break;
      case mjGEOM_CYLINDER: g.shape = Shape::Cylinder; break;
      default: g.shape = Shape::Box; break;
    }
    for (int k = 0; k < 3; ++k) g.size[k] = m->geom_size[3 * i + k];
    g.body = m->geom_bodyid[i];
    g.placement = oMi[static_cast<std::size_t>(g.body)].actInv(pose(d->geom_xpos + 3 * i, d->geom_xmat + 9 * i));
    g.contype = static_cast<std::uint32_t>(m->geom_contype[i]), g.conaffinity = static_cast<std::uint32_t>(m->geom_conaffinity[i]);
    g.margin = m->geom_margin[i];
    geoms.push_back(g);
  }
  CollisionWorld w(geoms, {}, 256);
  for (int b = 1; b < m->nbody; ++b)
    if (m->body_parentid[b] > 0) w.exclude_body_pair(b, m->body_parentid[b]);
  for (int e = 0; e < m->nexclude; ++e) w.exclude_body_pair(m->exclude_signature[e] >> 16, m->exclude_signature[e] & 0xFFFF);
  std::vector<ContactPoint> out(256);
  out.resize(static_cast<std::size_t>(w.detect(oMi, out)));
  return out;
}

// Every MuJoCo contact has a sinew twin: same geoms, normal, point, depth (scaled, see below).
void expect_same_contacts(const MjScene& s, const std::vector<ContactPoint>& ours, double tol_depth, double mj_depth_scale) {
  for (int k = 0; k < s.d->ncon; ++k) {
    const mjContact& c = s.d->contact[k];
    const Vector3 n(c.frame[0], c.frame[1], c.frame[2]), p(c.pos[0], c.pos[1], c.pos[2]);
    const auto it = std::find_if(ours.begin(), ours.end(), [&](const ContactPoint& q) {
      const bool same = q.geom_a == c.geom1 && q.geom_b == c.geom2;
      const bool swapped = q.geom_a == c.geom2 && q.geom_b == c.geom1;
      const Vector3 qn = swapped ? Vector3(-q.normal) : q.normal;
      return (same || swapped) && (qn - n).norm() < 1e-6 && std::abs(q.depth + mj_depth_scale * c.dist) < tol_depth && (q.position - p).norm() < 1e-6;
    });
    EXPECT_TRUE(it != ours.end()) << "MuJoCo contact " << k << " geoms " << c.geom1 << "-" << c.geom2 << " at " << p.transpose() << " dist " << c.dist << " n " << n.transpose();
  }
}

// mj_depth_scale: MuJoCo 2.2's box-box routine reports dist as half the penetration (its contact
// point is midway between surfaces 1 mm apart while dist = -0.5 mm); the others report it whole.
void compare(const std::string& body_xml, int expected_count, double tol_depth, double mj_depth_scale = 1.0) {
  const MjScene s("<mujoco><compiler angle='radian'/><worldbody><geom name='floor' type='plane' size='0 0 1'/>" + body_xml + "</worldbody></mujoco>");
  ASSERT_NE(s.d, nullptr);
  const auto ours = sinew_contacts(s);
  ASSERT_EQ(s.d->ncon, expected_count);
  ASSERT_EQ(static_cast<int>(ours.size()), expected_count);
  expect_same_contacts(s, ours, tol_depth, mj_depth_scale);
  double mj_max = -1e300, our_max = -1e300;
  for (int k = 0; k < s.d->ncon; ++k) mj_max = std::max(mj_max, -mj_depth_scale * s.d->contact[k].dist);
  for (const auto& q : ours) our_max = std::max(our_max, q.depth);
  EXPECT_NEAR(mj_max, our_max, tol_depth);
}

}  // namespace

TEST(CollisionMujoco, SphereOnPlane) {
  compare("<body pos='0.3 -0.2 0.098'><freejoint/><geom type='sphere' size='0.1'/></body>", 1, 1e-12);
}

TEST(CollisionMujoco, TiltedBoxOnPlane) {
  // resting on an edge (2 corners) and flat (4 corners)
  compare("<body pos='0 0 0.069' euler='0.7853981633974483 0 0'><freejoint/><geom type='box' size='0.05 0.05 0.05'/></body>", 2, 1e-12);
  compare("<body pos='0.1 0.2 0.049' euler='0 0 0.4'><freejoint/><geom type='box' size='0.05 0.08 0.05'/></body>", 4, 1e-12);
}

TEST(CollisionMujoco, CapsuleOnPlane) {
  compare("<body pos='0 0 0.049' euler='0 1.5707963267948966 0'><freejoint/><geom type='capsule' size='0.05 0.2'/></body>", 2, 1e-12);
}

TEST(CollisionMujoco, BoxOnBoxOffset) {
  // a static box and a box on it, offset and slightly sunk: the 4 corners of the overlap
  compare("<geom type='box' size='0.1 0.1 0.05' pos='0 0 0.5'/>"
          "<body pos='0.04 -0.03 0.599'><freejoint/><geom type='box' size='0.05 0.05 0.05'/></body>", 4, 1e-9, 2.0);
  compare("<geom type='box' size='0.1 0.1 0.05' pos='0 0 0.5'/>"
          "<body pos='-0.03 0.02 0.596' euler='0 0 0.3'><freejoint/><geom type='box' size='0.05 0.05 0.05'/></body>", 4, 1e-9, 2.0);
}

TEST(CollisionMujoco, RoundShapesAboveTheFloor) {
  // static geoms at z ~ 1 and a free one touching them: no floor contact
  compare("<geom type='capsule' size='0.05 0.2' pos='0 0 1' euler='0 1.5707963267948966 0'/>"
          "<body pos='0.1 0.03 1.09' euler='1.5707963267948966 0 0'><freejoint/><geom type='capsule' size='0.045 0.1'/></body>", 1, 1e-12);
  compare("<geom type='capsule' size='0.05 0.2' pos='0 0 1'/>"
          "<body pos='0.12 0.05 1.1'><freejoint/><geom type='sphere' size='0.09'/></body>", 1, 1e-12);
  compare("<geom type='box' size='0.1 0.2 0.3' pos='0 0 1' euler='0.3 0.2 0.1'/>"
          "<body pos='0.1 0.22 1.0'><freejoint/><geom type='sphere' size='0.1'/></body>", 1, 1e-12);
}

TEST(CollisionMujoco, CapsuleLyingOnABox) {
  compare("<geom type='box' size='0.3 0.3 0.05' pos='0 0 1'/>"
          "<body pos='0.05 0.02 1.079' euler='0 1.5707963267948966 0.3'><freejoint/><geom type='capsule' size='0.03 0.1'/></body>", 2, 1e-9);
}

TEST(CollisionMujoco, TumblingPileInitialPoses) {
  // scenarios/pile10.xml at t = 0: overlapping rotated cubes (face, edge and corner contacts). Per
  // colliding pair: the same pairs, the same normal, and the same deepest penetration (MuJoCo's
  // face-face contacts report half of it, its edge contacts all of it)
  const MjScene s = MjScene::file(std::string(SINEW_MODELS_DIR) + "/scenes/pile10.xml");
  ASSERT_NE(s.d, nullptr);
  const auto ours = sinew_contacts(s);
  std::vector<std::pair<int, int>> pairs;
  for (int k = 0; k < s.d->ncon; ++k) {
    const mjContact& c = s.d->contact[k];
    const std::pair<int, int> p(std::min(c.geom1, c.geom2), std::max(c.geom1, c.geom2));
    if (std::find(pairs.begin(), pairs.end(), p) != pairs.end()) continue;
    pairs.push_back(p);
    double mj = 0.0, us = 0.0;
    Vector3 n(c.frame[0], c.frame[1], c.frame[2]);
    if (c.geom1 > c.geom2) n = -n;
    for (int j = 0; j < s.d->ncon; ++j)
      if (std::min(s.d->contact[j].geom1, s.d->contact[j].geom2) == p.first && std::max(s.d->contact[j].geom1, s.d->contact[j].geom2) == p.second)
        mj = std::max(mj, -s.d->contact[j].dist);
    int found = 0;
    for (const auto& q : ours)
      if (q.geom_a == p.first && q.geom_b == p.second) {
        ++found, us = std::max(us, q.depth);
        EXPECT_LT((q.normal - n).norm(), 1e-9) << p.first << "-" << p.second;
      }
    EXPECT_GT(found, 0) << p.first << "-" << p.second;
    EXPECT_TRUE(std::abs(us - mj) < 1e-9 || std::abs(us - 2 * mj) < 1e-9) << p.first << "-" << p.second << ": " << us << " vs MuJoCo " << mj;
  }
  EXPECT_GE(pairs.size(), 6u);
  for (const auto& q : ours)  // and no pair MuJoCo does not see
    EXPECT_TRUE(std::find(pairs.begin(), pairs.end(), std::make_pair(q.geom_a, q.geom_b)) != pairs.end());
}

TEST(CollisionMujoco, SameContactsOnTheHumanoidAndTheGo2AlongMujocosTrajectories) {
  // capsules, spheres, boxes and cylinders on the floor and on each other, MuJoCo's parent filter:
  // every contact equal (count, geoms, normal, point, depth, gaps within the margin included)
  struct Run {
    std::string path;
    bool keyframe;
    int steps;
  };
  const std::string humanoid = "/usr/share/mujoco/model/humanoid/humanoid.xml";
  std::vector<Run> runs = {{std::string(SINEW_MODELS_DIR) + "/scenes/go2_collision.xml", true, 200},
                           {std::string(SINEW_MODELS_DIR) + "/scenes/go2_collision.xml", true, 500}};
  if (std::ifstream(humanoid).good())
    for (const int n : {150, 250, 400, 1000}) runs.push_back({humanoid, false, n});
  int total = 0;
  for (const Run& r : runs) {
    MjScene s = MjScene::file(r.path);
    ASSERT_NE(s.d, nullptr) << r.path;
    if (r.keyframe) mj_resetDataKeyframe(s.m, s.d, 0);
    for (int k = 0; k < r.steps; ++k) mj_step(s.m, s.d);
    mj_forward(s.m, s.d);
    const auto ours = sinew_contacts(s);
    EXPECT_EQ(static_cast<int>(ours.size()), s.d->ncon) << r.path << " after " << r.steps;
    expect_same_contacts(s, ours, 1e-9, 1.0);
    total += s.d->ncon;
  }
  EXPECT_GT(total, 20);
}

TEST(CollisionMujoco, CylinderOnPlaneDeepestPoint) {
  // MuJoCo samples a flat-standing cylinder's rim at 3 points 120 degrees apart, sinew at 4 (90
  // degrees): compare the deepest point (position and depth) and that both see the contact
  for (const char* euler : {"0 0 0", "0.01 0 0", "0.2 0.1 0", "0.7 0 0.3"}) {
    const MjScene s("<mujoco><compiler angle='radian'/><worldbody><geom type='plane' size='0 0 1'/>"
                    "<body pos='0.1 0.2 0.0955' euler='" + std::string(euler) + "'><freejoint/><geom type='cylinder' size='0.05 0.1'/></body></worldbody></mujoco>");
    ASSERT_NE(s.d, nullptr);
    const auto ours = sinew_contacts(s);
    ASSERT_GT(s.d->ncon, 0) << euler;
    ASSERT_FALSE(ours.empty()) << euler;
    int km = 0;
    for (int k = 1; k < s.d->ncon; ++k)
      if (s.d->contact[k].dist < s.d->contact[km].dist) km = k;
    const auto it = std::max_element(ours.begin(), ours.end(), [](const ContactPoint& a, const ContactPoint& b) { return a.depth < b.depth; });
    EXPECT_NEAR(it->depth, -s.d->contact[km].dist, 1e-12) << euler;
    EXPECT_LT((it->position - Vector3(s.d->contact[km].pos[0], s.d->contact[km].pos[1], s.d->contact[km].pos[2])).norm(), 1e-9) << euler;
  }
}
