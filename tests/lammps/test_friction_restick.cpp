/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

// Dry friction that sticks again after a slip, on the ground (fix ground, plane and sphere) and
// between masses (pair_style bumper with friction), against the rigid Coulomb law with static
// and dynamic coefficients: a mass launched up a slope stops and stays; the spring-block
// stick-slip oscillation (its stick phases, slip lengths and period); a tangential force that
// reverses sinusoidally, below mu_s N (stuck throughout) and above (the predicted slips and the
// area of the hysteresis loop); the ledger monotone and closed.
#include "cement_test.h"

#include "fix.h"
#include "modify.h"

#include "gtest/gtest.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace CementTest;

namespace {

const double G = 9.81;
const double L = 1000.0;    // bumper threshold: a flat "ground" mass

enum Contact { GROUND_PLANE, GROUND_SPHERE, BUMPER };

const char *name_of(Contact c)
{
  return c == GROUND_PLANE ? "fix ground plane" : (c == GROUND_SPHERE ? "fix ground sphere"
                                                                       : "pair bumper");
}

// A unit mass (group `mover`, its position and velocity along x in v_x and v_v) resting on a flat
// contact at z = 0 of stiffness k (normal and tangential, critically damped: gamma = 2 sqrt(k)),
// moving along x, under gravity tilted by atan(tan_theta) (downhill = +x); the contact's energy is
// in pe, its dissipation in v_lost, the friction's part of it in v_fric. The ground sphere is a
// hollow sphere of radius L about (0, 0, L): as flat for the mover as the bumper's partner, a
// mass L below it that is never integrated. models() is what a restart file does not hold.
std::string models(Contact c, double k, double tan_theta, double mu_s, double mu_d,
                   bool restarted = false)
{
  const double cs = 1.0 / std::sqrt(1.0 + tan_theta * tan_theta), sn = tan_theta * cs;
  const std::string law = "kt " + num(k) + " gamma_t " + num(2.0 * std::sqrt(k)) + " mu_s " +
      num(mu_s) + " mu_d " + num(mu_d);
  std::string s = "group mover type 2\ncomm_modify vel yes\n";
  if (c == BUMPER) {
    if (!restarted)
      s += "pair_style bumper " + num(L + 0.5) + "\npair_coeff * * " + num(k) + " " + num(L) + " " +
          num(2.0 * std::sqrt(k)) + " " + law + "\n";
    s += "compute lost all cement/dissipated\nvariable lost equal c_lost\n"
         "variable fric equal c_lost[5]\n";
  } else {
    s += c == GROUND_PLANE
        ? "fix floor all ground plane z 0 kn " + num(k) + " gamma_n " + num(2.0 * std::sqrt(k)) +
            " " + law
        : "fix floor all ground sphere 0 0 " + num(L) + " " + num(L) + " kn " + num(k) +
            " gamma_n " + num(2.0 * std::sqrt(k)) + " " + law;
    s += "\nfix_modify floor energy yes\nvariable lost equal f_floor[5]+f_floor[6]\n"
         "variable fric equal f_floor[5]\n";
  }
  const std::string id = (c == BUMPER) ? "2" : "1";
  return s + "fix g mover gravity " + num(G) + " vector " + num(sn) + " 0 " + num(-cs) +
      "\nfix_modify g energy yes\nfix 1 mover nve\ntimestep 1e-4\nthermo 0\n"
      "variable x equal x[" + id + "]\nvariable v equal vx[" + id + "]\n";
}

std::string scene(Contact c, double k, double tan_theta, double mu_s, double mu_d)
{
  const double cs = 1.0 / std::sqrt(1.0 + tan_theta * tan_theta);
  std::string s = "units si\natom_style atomic\natom_modify map array\nboundary f f f\n"
                  "region box block -1500 1500 -1500 1500 -1500 1500\ncreate_box 2 box\n"
                  "mass * 1.0\n";
  const double delta = G * cs / k;    // the penetration at rest
  if (c == BUMPER)
    s += "create_atoms 1 single 0 0 0 units box\ncreate_atoms 2 single 0 0 " + num(L - delta) +
        " units box\n";
  else
    s += "create_atoms 2 single 0 0 " + num(-delta) + " units box\n";
  return s + models(c, k, tan_theta, mu_s, mu_d) + "run 2000 post no\n";
}

// the rows of a `fix vector` (every sample it took) of n values (n = 1: a global vector)
std::vector<std::vector<double>> rows_of(LAMMPS_NS::LAMMPS *lmp, const char *id, int n)
{
  auto *f = lmp->modify->get_fix_by_id(id);
  const int rows = (n == 1) ? f->size_vector : f->size_array_rows;
  std::vector<std::vector<double>> r(rows, std::vector<double>(n));
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < n; ++j) r[i][j] = (n == 1) ? f->compute_vector(i) : f->compute_array(i, j);
  return r;
}

// The slips of a series of (t, x, v): the intervals where |v| > vth.
struct Slip {
  double t0, t1, dx;
};

// (moves shorter than dmin are the contact's elastic give, not slips)
std::vector<Slip> slips_of(const std::vector<std::vector<double>> &s, double vth, double dmin)
{
  std::vector<Slip> out;
  bool in = false;
  Slip cur{0, 0, 0};
  double x0 = 0.0;
  for (const auto &row : s) {
    const bool moving = std::fabs(row[2]) > vth;
    if (moving && !in) {
      cur.t0 = row[0];
      x0 = row[1];
      in = true;
    } else if (!moving && in) {
      cur.t1 = row[0];
      cur.dx = row[1] - x0;
      if (std::fabs(cur.dx) >= dmin) out.push_back(cur);
      in = false;
    }
  }
  return out;
}

}    // namespace

// a spring K whose end moves at V from where the mover was at time v_t0 (v_xa)
std::string drive(double K, double V)
{
  return "variable fx equal " + num(K) + "*(" + num(V) + "*(time-v_t0)-(v_x-v_xa))\n"
         "fix pull mover addforce v_fx 0 0\nvariable t equal time-v_t0\n";
}

class FrictionRestick : public LammpsTest, public ::testing::WithParamInterface<Contact> {};

// tan(theta) = 0.55 between mu_d = 0.5 and mu_s = 0.6: launched uphill at 1 m/s, the mass climbs
// v0^2 / (2 g (sin + mu_d cos)), stops, and static friction holds it there for good.
TEST_P(FrictionRestick, LaunchedUphillStopsAndStays)
{
  const double t = 0.55, mu_s = 0.6, mu_d = 0.5, v0 = 1.0, k = 1e5, dt = 1e-4;
  const double cs = 1.0 / std::sqrt(1.0 + t * t), sn = t * cs;
  commands(scene(GetParam(), k, t, mu_s, mu_d) +
           "compute ke all ke\nvariable led equal c_ke+pe+v_lost\nrun 0 post no\n"
           "variable x0 equal $(v_x:%.17g)\nvariable lost0 equal $(v_lost:%.17g)\nvelocity mover set " + num(-v0) + " 0 0 units box\n"
           "run 0 post no\nvariable e0 equal $(v_led:%.17g)\nfix led all vector 10 v_led\n"
           "fix fric all vector 10 v_fric\nrun 10000 post no");
  const double climb = equal("v_x0") - equal("v_x");
  const double expect = v0 * v0 / (2.0 * G * (sn + mu_d * cs));    // 0.0554 m
  // set moving while held, the mass slides once its spring has passed mu_s N, a step later (the
  // spring goes 2 mu_s N / k < v0 dt); until then its dashpot brakes it with at most 2 mu_s N
  // (kernels/ground_contact.h, held_dashpot()), over the first half-kick and that step
  const double dv = 2.0 * mu_s * G * cs * 1.5 * dt;
  EXPECT_LE(climb, expect * (1.0 + 1e-3)) << name_of(GetParam());
  EXPECT_GE(climb, expect * (1.0 - dv / v0) * (1.0 - dv / v0) * (1.0 - 1e-3)) << name_of(GetParam());
  const double xstop = equal("v_x");
  command("run 10000 post no");    // one second more: no creep
  EXPECT_LT(std::fabs(equal("v_x") - xstop), 1e-9) << name_of(GetParam());
  EXPECT_LT(std::fabs(equal("v_v")), 1e-8) << name_of(GetParam());
  if (GetParam() != BUMPER) EXPECT_EQ(equal("f_floor[2]"), 1.0);    // sticking
  // the ledger: monotone, and KE + PE + what was dissipated constant (to velocity-Verlet's
  // bounded error, far below the 1/2 m v0^2 = 0.5 J that went)
  const auto led = rows_of(lmp, "led", 1), fric = rows_of(lmp, "fric", 1);
  double dev = 0.0;
  for (size_t i = 0; i < led.size(); ++i) dev = std::max(dev, std::fabs(led[i][0] - equal("v_e0")));
  ASSERT_GE(led.size(), 1000u);
  for (size_t i = 1; i < fric.size(); ++i) ASSERT_GE(fric[i][0], fric[i - 1][0]) << i;
  // the kinetic energy went up the slope (m g sin d) and into friction
  EXPECT_NEAR(equal("v_lost") - equal("v_lost0"), 0.5 * v0 * v0 - G * sn * climb,
              1e-3 * 0.5 * v0 * v0);
  EXPECT_LT(dev, 1e-3 * 0.5 * v0 * v0) << name_of(GetParam());
  std::fprintf(stderr, "%s: climbed %.6f m (rigid Coulomb %.6f), ledger within %.2g J\n",
               name_of(GetParam()), climb, expect, dev);
}

// A mass pulled through a soft spring (K, its end moving at V) on a flat contact: it sticks
// until the spring pulls mu_s N, slips under mu_d N for half an oscillation of the spring,
// sticks again with the spring at (2 mu_d - mu_s) N, and so on. With y0 = (mu_s - mu_d) N / K,
// w = sqrt(K / m): slip time (2 pi - 2 atan(y0 w / V)) / w, slip length V t_slip + 2 y0, stick
// time 2 y0 / V. The contact lets go when its spring, not spring and dashpot, passes mu_s N: a
// load rising at F' is let go at mu_s N + tau F', tau = gamma_t / k_t (2 ms here), which
// makes y0 = ((mu_s - mu_d) N + tau K V) / K, 0.5 % more.
TEST_P(FrictionRestick, SpringBlockStickSlip)
{
  const double mu_s = 0.6, mu_d = 0.4, K = 100.0, V = 0.05, N = G, k = 1e6;
  const double tau = 2.0 * std::sqrt(k) / k;
  const double y0 = ((mu_s - mu_d) * N + tau * K * V) / K, w = std::sqrt(K);
  const double t_slip = (2.0 * M_PI - 2.0 * std::atan(y0 * w / V)) / w;
  const double d_slip = V * t_slip + 2.0 * y0, t_stick = 2.0 * y0 / V;
  commands(scene(GetParam(), k, 0.0, mu_s, mu_d) + "variable xa equal $(v_x:%.17g)\n"
           "variable t0 equal $(time:%.17g)\n" + drive(K, V) +
           "fix s all vector 2 v_t v_x v_v\nrun 60000 post no");
  const auto sl = slips_of(rows_of(lmp, "s", 3), 2e-3, 1e-3);
  ASSERT_GE(sl.size(), 4u) << name_of(GetParam());
  // the first stick ends when the spring reaches mu_s N: t = (mu_s N + tau K V) / (K V)
  EXPECT_NEAR(sl[0].t0, (mu_s * N + tau * K * V) / (K * V), 2e-3) << name_of(GetParam());
  for (size_t i = 1; i < sl.size(); ++i) {
    const double stick = sl[i].t0 - sl[i - 1].t1, slip = sl[i].t1 - sl[i].t0;
    std::fprintf(stderr, "%s: slip %zu: %.4f s, %.5f m; stick before it %.4f s "
                 "(model %.4f s, %.5f m, %.4f s)\n", name_of(GetParam()), i, slip, sl[i].dx,
                 stick, t_slip, d_slip, t_stick);
    if (sl[i].t1 == 0.0) continue;    // cut by the end of the run
    // (the slip is seen from 2 mm/s on: about 1 ms late at its start and early at its end)
    EXPECT_NEAR(slip, t_slip, 4e-3) << name_of(GetParam()) << " slip " << i;
    EXPECT_NEAR(sl[i].dx, d_slip, 2e-3 * d_slip) << name_of(GetParam()) << " slip " << i;
    EXPECT_NEAR(stick, t_stick, 4e-3) << name_of(GetParam()) << " slip " << i;
  }
  // the steady period, from first slips' starts
  const double period = (sl.back().t0 - sl[1].t0) / static_cast<double>(sl.size() - 2);
  EXPECT_NEAR(period, t_slip + t_stick, 1e-3 * (t_slip + t_stick)) << name_of(GetParam());
}

// A tangential force F0 sin(2 pi f t) on a mass resting on a flat contact. Below mu_s N it never
// slips (the spring gives F0 / kt). Above, the rigid Coulomb law: stuck until |F| = mu_s N, then
// m v' = F - mu_d N sign(v) until v = 0, stuck again until F = -mu_s N, the same the other way:
// slips of equal length D each half period, the hysteresis loop of friction against position of
// area 2 mu_d N D a period. As above, the contact lets go at F - tau F' = mu_s N.
TEST_P(FrictionRestick, ReversingForceBelowAndAboveTheStaticLimit)
{
  const double mu_s = 0.6, mu_d = 0.4, N = G, f = 2.0, w = 2.0 * M_PI * f, k = 1e6;
  const double tau = 2.0 * std::sqrt(k) / k;
  for (const double ratio : {0.8, 1.3}) {
    restart_instance();
    const double F0 = ratio * mu_s * N;
    commands(scene(GetParam(), k, 0.0, mu_s, mu_d) +
             "variable xa equal $(v_x:%.17g)\nvariable t0 equal $(time:%.17g)\n"
             "variable t equal time-v_t0\nvariable fx equal " + num(F0) + "*sin(" + num(w) +
             "*v_t)\nfix push mover addforce v_fx 0 0\nvariable lost0 equal $(v_lost:%.17g)\n"
             "fix s all vector 2 v_t v_x v_v\nrun 15600 post no");
    const auto rows = rows_of(lmp, "s", 3);
    if (ratio < 1.0) {
      double xmax = 0.0;
      for (const auto &r : rows) xmax = std::max(xmax, std::fabs(r[1] - equal("v_xa")));
      EXPECT_LT(xmax, 1.2 * F0 / k) << name_of(GetParam());
      EXPECT_TRUE(slips_of(rows, 2e-3, 0.0).empty()) << name_of(GetParam());
      continue;
    }
    // the prediction of the first slip: it starts where F - tau F' = mu_s N, from rest
    double lo = 0.0, hi = 0.25 / f;
    auto pull = [&](double t) {
      return F0 * (std::sin(w * t) - tau * w * std::cos(w * t)) - mu_s * N;
    };
    for (int i = 0; i < 200; ++i) (pull(0.5 * (lo + hi)) < 0.0 ? lo : hi) = 0.5 * (lo + hi);
    const double t0 = 0.5 * (lo + hi);
    auto vel = [&](double t) {    // unit mass
      return F0 / w * (std::cos(w * t0) - std::cos(w * t)) - mu_d * N * (t - t0);
    };
    lo = 0.25 / f;
    hi = 0.5 / f + t0;    // v > 0 at lo, < 0 at hi
    ASSERT_GT(vel(lo), 0.0);
    ASSERT_LT(vel(hi), 0.0);
    for (int i = 0; i < 200; ++i) (vel(0.5 * (lo + hi)) > 0.0 ? lo : hi) = 0.5 * (lo + hi);
    const double t1 = 0.5 * (lo + hi);
    ASSERT_LE(std::fabs(F0 * std::sin(w * t1)), mu_s * N);    // it does stick at t1
    double D = 0.0;
    const int n = 20000;
    for (int i = 0; i < n; ++i) D += vel(t0 + (i + 0.5) * (t1 - t0) / n) * (t1 - t0) / n;
    // (a threshold above the stuck spring's rate, F0 w / kt = 0.1 mm/s)
    const auto sl = slips_of(rows, 2e-3, 1e-3);
    ASSERT_GE(sl.size(), 5u) << name_of(GetParam());
    for (size_t i = 0; i + 1 < sl.size(); ++i) {
      const double start = t0 + 0.5 * i / f, end = t1 + 0.5 * i / f, dx = (i % 2 ? -D : D);
      std::fprintf(stderr, "%s: slip %zu from %.4f to %.4f s by %.6f m (model %.4f %.4f %.6f)\n",
                   name_of(GetParam()), i, sl[i].t0, sl[i].t1, sl[i].dx, start, end, dx);
      EXPECT_NEAR(sl[i].t0, start, 2e-3) << name_of(GetParam()) << " slip " << i;
      EXPECT_NEAR(sl[i].t1, end, 2e-3) << name_of(GetParam()) << " slip " << i;
      EXPECT_NEAR(sl[i].dx, dx, 3e-3 * D) << name_of(GetParam()) << " slip " << i;
    }
    // the loop's area: what the contact took in the 1.56 s (3 periods and the slip that ends
    // them, before the next begins), against 2 mu_d N D a period (the dashpots take a little
    // besides, while the contact is stuck)
    ASSERT_EQ(sl.size(), 6u) << name_of(GetParam());
    const double loop = 3 * 2.0 * mu_d * N * D, took = equal("v_lost") - equal("v_lost0");
    std::fprintf(stderr, "%s: dissipated %.5f J in 3 periods, loop area %.5f J\n",
                 name_of(GetParam()), took, loop);
    EXPECT_GE(took, loop * (1.0 - 3e-3)) << name_of(GetParam());
    EXPECT_LE(took, loop * (1.0 + 1e-2)) << name_of(GetParam());
  }
}

INSTANTIATE_TEST_SUITE_P(Contacts, FrictionRestick,
                         ::testing::Values(GROUND_PLANE, GROUND_SPHERE, BUMPER),
                         [](const ::testing::TestParamInfo<Contact> &i) {
                           return std::string(i.param == GROUND_PLANE
                                                  ? "GroundPlane"
                                                  : (i.param == GROUND_SPHERE ? "GroundSphere"
                                                                              : "Bumper"));
                         });

// The spring-block written in the middle of a slip and read back: the slide, its end, the stick
// that follows and the next slip go as in the run that was not interrupted.
TEST_P(FrictionRestick, RestartMidSlipContinuesThroughTheRestick)
{
  const std::string file = std::string(CEMENT_BINARY_DIR) + "/friction_restick_" +
      std::to_string(static_cast<int>(GetParam())) + ".restart";
  const double mu_s = 0.6, mu_d = 0.4, K = 100.0, V = 0.05, k = 1e6;
  commands(scene(GetParam(), k, 0.0, mu_s, mu_d) + "variable xa equal $(v_x:%.17g)\n"
           "variable t0 equal $(time:%.17g)\n" + drive(K, V) + "run 13000 post no");
  ASSERT_GT(std::fabs(equal("v_v")), 0.05) << "written mid-slip";
  const double xa = equal("v_xa"), t0 = equal("v_t0"), fr_written = equal("v_fric");
  command("write_restart " + file);
  command("run 12000 post no");    // the slip ends at 1.55 s, the next begins at 2.3 s
  const double x = equal("v_x"), v = equal("v_v"), fr = equal("v_fric");
  restart_instance();
  commands("read_restart " + file + "\n" + models(GetParam(), k, 0.0, mu_s, mu_d, true) +
           "variable xa equal " + num(xa) + "\nvariable t0 equal " + num(t0) + "\n" +
           drive(K, V) + "run 12000 post no");
  EXPECT_NEAR(equal("v_x"), x, 1e-12 * std::fabs(x) + 1e-15) << name_of(GetParam());
  EXPECT_NEAR(equal("v_v"), v, 1e-9) << name_of(GetParam());
  // (a pair style's ledger starts again at a read_restart: compute cement/dissipated's doc page)
  const double fr_read = (GetParam() == BUMPER) ? fr - fr_written : fr;
  EXPECT_NEAR(equal("v_fric"), fr_read, 1e-10 * fr) << name_of(GetParam());
  EXPECT_GT(fr - fr_written, 0.05) << name_of(GetParam());    // the slip went on after the write
  std::remove(file.c_str());
}

// newton off gives the bumper's friction the same re-sticking (each pair computed on both sides)
TEST_F(LammpsTest, BumperStickSlipSameWithNewtonOff)
{
  std::vector<double> x[2];
  for (int off = 0; off < 2; ++off) {
    restart_instance();
    std::string s = scene(BUMPER, 1e6, 0.0, 0.6, 0.4);
    s.insert(s.find("atom_modify"), off ? "newton off\n" : "newton on\n");
    commands(s + "variable xa equal $(v_x:%.17g)\nvariable t0 equal $(time:%.17g)\n" +
             drive(100.0, 0.05) + "run 25000 post no");
    x[off] = {equal("v_x"), equal("v_v"), equal("v_fric")};
  }
  for (int m = 0; m < 3; ++m) EXPECT_NEAR(x[1][m], x[0][m], 1e-12 * std::fabs(x[0][m]) + 1e-15);
  EXPECT_GT(x[0][2], 0.1);    // it slipped (and stuck again: 2.5 s hold two slips)
}

