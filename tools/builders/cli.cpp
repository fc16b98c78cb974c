/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   lammps-cement builders: cement-build, geometry -> links -> check -> write.
------------------------------------------------------------------------- */

#include "cli.h"

#include "assembly.h"
#include "atom_check.h"
#include "geometry.h"
#include "network.h"
#include "options.h"
#include "material.h"
#include "scene_check.h"
#include "scene.h"
#include "size.h"
#include "writer.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <new>
#include <ostream>
#include <set>
#include <sstream>

namespace CementBuild {

std::string usage()
{
  return R"(usage: cement-build WHAT -o FILE [options]

Writes the atoms of Luciani & Godard (1997) and assemblies of them as LAMMPS data files
(atom_style bond, read_data) or molecule files (molecule, create_atoms mol, fix pour), and a
bond_coeff include file FILE.coeffs next to them. Every atom is relaxed to its prestressed
equilibrium (at rest: the energy is the prestress only) and checked before anything is written.

WHAT (one atom):
  cube                  8 masses, 16 links
  parallelepiped        4 x 2 x 2 cubes: 45 masses, 160 links  (--cells NX NY NZ)
  lego                  the parallelepiped + one stud per top cell: 53 masses, 192 links
  hexagonal-compact     the hcp prism: 17 masses (58 links, paper 61: see doc/builders.md)
  hexagonal-stackable   + 3 nesting masses: 20 masses (67 links, paper 70)
  triple-hexagonal      3 stackable prisms in a row, 8 masses merged: 52 masses (193, paper 191)
  slat                  flat 2 x 6 grid: 12 masses, 38 links
  helix                 N masses, 3N-6 + N-4 links  (--masses N, default 100)
  wedge                 a voussoir: the parallelepiped's cells bent round an arch centre (the
                        origin), filling --angle degrees of arch  (--cells NX NY NZ, --angle)
WHAT (assemblies, each atom its own molecule ID, bottom row first):
  column                --blocks N triple-hexagonal atoms stacked (default 3)
  wall                  --of hexa|lego|ATOM --rows R --columns C [--stagger]
WHAT (sub-commands):
  scene FILE            any structure: atoms placed by a scene file, with their cement bonds
                        (cement-build scene --help for the format)
  check DATA            the scales of a scene before it runs: stable timestep, wave speed
                        against the impact, the standing structure's cement forces against
                        its strength, with verdicts (cement-build check --help)
  material              links and cement from a Young's modulus, a tensile strength and a
                        fracture energy (cement-build material --help)

Options (SI units; defaults in brackets; allowed ranges after them):
  -o, --output FILE     file to write (required); FILE.coeffs is written next to it
  --format data|molecule                                            [data]
  --coeffs FILE         where to write the bond_coeff include file   [FILE.coeffs]
                        (not the same file as -o)
  --spacing A           link length a (edge, nearest neighbour, helix c)  [0.02]  1e-9 to 1e6
  --mass M              mass of every point mass                     [0.01]  1e-30 to 1e30
  --k K                 link stiffness (N/m)                         [500]   1e-30 to 1e30
  --gamma G             link damping (N s/m)                         [0]     0 to 1e30
  --prestress P         struts (body diagonals, helix i-i+4) are P longer than built,
                        which puts the outer links under tension     [0.02; slat, helix 0]
                        0 to 0.5 (0.5 excluded); not for the slat (it has no struts)
  --cells NX NY NZ      cells of the parallelepiped / Lego / wedge [4 2 2]  1 to 100000 each,
                        at most 1e6 masses (and the memory this machine has)
  --angle DEG           the angle of arch a wedge fills, degrees      [20]    0 to 90, 0 excluded
                        (two wedges turned by DEG about y are --gap apart at mid-thickness)
  --thickness T         a wedge's radial thickness (NZ cells of T/NZ)  [NZ a]  above 0
  --masses N            masses of the helix                          [100]   5 to 450
  --blocks N            atoms in a column (column only)              [3]     1 to 1e6
  --rows R --columns C  atoms in a wall (wall only)                  [2 x 3] 1 to 1e6 each
  --of NAME             atom of a wall (wall only): hexa (= triple-hexagonal), lego, ...   [lego]
  --gap G               clearance between neighbouring atoms (also the cb_pitch_* of the
                        .coeffs file)                                [0.002] 0 to 10 a
  --stagger             shift odd wall rows by half an atom (brick bond; not hexagonal)
  --cement-types N      bond types reserved after the link types for the cement  [1]  0 to 100
                        (0: no reserved type, and Bond Coeffs are written in the data file)
  --extra-bonds N       'extra bond per atom' headroom for cement bonds (data files) [6] 0 to 1000
  --extra-specials N    'extra special per atom' headroom (data files)         [6] 0 to 1000
  --margin M            box margin around the masses (data files)    [2 a]   above 0 up to 1000 a
  --hybrid              bond_coeff lines name the viscoelastic sub-style (bond_style hybrid)
  --diameter D          molecule files: add Diameters (D) and Masses sections, for
                        atom_style hybrid bond sphere and fix pour (which needs them)
                                                                     above 0 up to 10 a
  --quiet               print nothing on success
  -h, --help            this text

An option that does not apply to WHAT (or to the --format) is an error, as is an option given
twice. At most 2e7 masses are written (larger walls: inputs/large_wall.in).

Bond types: 1..n are the atom's links (listed in the files and on output), n+1.. are reserved
for cement bonds made in LAMMPS by create_bonds after the atoms have settled.
)";
}

namespace {

struct Request {
  std::string what, output, coeffs, format = "data", of = "lego";
  AtomParams atom;
  int blocks = 3;
  WallParams wall;
  WriteOptions write;
  bool quiet = false, help = false;
  std::set<std::string> given;             // options on the command line (canonical names)
  std::map<std::string, std::string> text; // as typed, for the checks made once --spacing is known
};

// the limits of the options (SI units); see --help and doc/builders.md
constexpr double kMinSpacing = 1e-9, kMaxSpacing = 1e6;     // m
constexpr double kMinPositive = 1e-30, kMaxPositive = 1e30; // mass, k, gamma
constexpr long long kMaxCells = 100000, kMaxCopies = 1000000;
constexpr int kMinHelix = 5, kMaxHelix = 450;

bool is_atom(const std::string &name)
{
  for (const auto &n : atom_names())
    if (n == name) return true;
  return false;
}

std::string known_atoms()
{
  std::string known;
  for (const auto &n : atom_names()) known += (known.empty() ? "" : ", ") + n;
  return known;
}

Request parse(const std::vector<std::string> &args)
{
  Request q;
  q.wall.rows = 2;
  q.wall.columns = 3;
  size_t i = 0;
  auto value = [&](const std::string &opt) -> const std::string & {
    if (i + 1 >= args.size()) throw BuildError(opt + " needs a value");
    return args[++i];
  };
  // a file or name value that is an option instead ("-o --quiet"): a forgotten value
  auto name_value = [&](const std::string &opt, const char *what) -> const std::string & {
    const std::string &v = value(opt);
    if (v.size() > 1 && v[0] == '-')
      throw BuildError(opt + " needs " + what + ", got '" + v + "' (an option: is the value missing?)");
    return v;
  };
  auto mark = [&](const std::string &opt) {
    if (opt != "--help" && !q.given.insert(opt).second)
      throw BuildError((opt == "--output" ? std::string("-o (--output)") : opt) +
                       " is given twice (give each option once)");
  };
  for (; i < args.size(); ++i) {
    const std::string a = args[i];
    const std::string opt = a == "-o" ? "--output" : (a == "-h" ? "--help" : a);
    if (opt == "--help") q.help = true;
    else if (opt == "--output") mark(opt), q.output = name_value(a, "a file name");
    else if (opt == "--coeffs") mark(opt), q.coeffs = name_value(a, "a file name");
    else if (opt == "--format") mark(opt), q.format = name_value(a, "'data' or 'molecule'");
    else if (opt == "--of") mark(opt), q.of = name_value(a, "an atom name");
    else if (opt == "--spacing")
      mark(opt), q.atom.spacing = number_in(a, value(a), kMinSpacing, kMaxSpacing, false, false, "m");
    else if (opt == "--mass")
      mark(opt), q.atom.mass = number_in(a, value(a), kMinPositive, kMaxPositive, false, false, "kg");
    else if (opt == "--k")
      mark(opt), q.atom.k = number_in(a, value(a), kMinPositive, kMaxPositive, false, false, "N/m");
    else if (opt == "--gamma")
      mark(opt), q.atom.gamma = number_in(a, value(a), 0.0, kMaxPositive, false, false, "N s/m");
    else if (opt == "--prestress")
      mark(opt), q.atom.prestress = number_in(a, value(a), 0.0, 0.5, false, true, "",
                                              "the fraction by which the struts are longer than built");
    else if (opt == "--cells") {
      mark(opt);
      if (i + 3 >= args.size())
        throw BuildError("--cells needs 3 integers NX NY NZ, got " + std::to_string(args.size() - i - 1));
      q.atom.nx = integer_in("--cells NX", args[++i], 1, kMaxCells);
      q.atom.ny = integer_in("--cells NY", args[++i], 1, kMaxCells);
      q.atom.nz = integer_in("--cells NZ", args[++i], 1, kMaxCells);
    } else if (opt == "--angle")
      mark(opt), q.atom.wedge_angle = number_in(a, value(a), 0.0, 90.0, true, false, "degrees");
    else if (opt == "--thickness")
      mark(opt), q.atom.wedge_thickness = number_in(a, value(a), 0.0, kMaxPositive, true, false, "m");
    else if (opt == "--masses") mark(opt), q.atom.helix_masses = integer_in(a, value(a), kMinHelix, kMaxHelix);
    else if (opt == "--blocks") mark(opt), q.blocks = integer_in(a, value(a), 1, kMaxCopies);
    else if (opt == "--rows") mark(opt), q.wall.rows = integer_in(a, value(a), 1, kMaxCopies);
    else if (opt == "--columns") mark(opt), q.wall.columns = integer_in(a, value(a), 1, kMaxCopies);
    else if (opt == "--cement-types") mark(opt), q.write.cement_types = integer_in(a, value(a), 0, 100);
    else if (opt == "--extra-bonds") mark(opt), q.write.extra_bonds = integer_in(a, value(a), 0, 1000);
    else if (opt == "--extra-specials") mark(opt), q.write.extra_specials = integer_in(a, value(a), 0, 1000);
    else if (opt == "--gap" || opt == "--margin" || opt == "--diameter") {
      // checked against --spacing once every option is read
      mark(opt);
      q.text[opt] = value(a);
      parse_number(a, q.text[opt]);
    } else if (opt == "--stagger") mark(opt), q.wall.stagger = true;
    else if (opt == "--hybrid") mark(opt), q.write.hybrid = true;
    else if (opt == "--quiet") mark(opt), q.quiet = true;
    else if (!a.empty() && a[0] == '-' && a.size() > 1) throw BuildError("unknown option '" + a + "' (see --help)");
    else if (a.empty()) throw BuildError("an empty argument: give an atom, 'column' or 'wall' (see --help)");
    else if (q.what.empty()) q.what = a;
    else throw BuildError("unexpected argument '" + a + "' (one WHAT only, see --help)");
  }
  if (q.help) return q;
  if (q.what.empty()) throw BuildError("nothing to build: give an atom, 'column' or 'wall' (see --help)");
  if (!is_atom(q.what) && q.what != "column" && q.what != "wall")
    throw BuildError("unknown atom '" + q.what + "' (known: " + known_atoms() + "; assemblies: column, wall)");
  if (q.output.empty() && !q.given.count("--output")) throw BuildError("no output file: give -o FILE");
  if (q.format != "data" && q.format != "molecule")
    throw BuildError("--format must be 'data' or 'molecule', got '" + q.format + "'");
  if (q.of == "hexa") q.of = "triple-hexagonal";
  if (q.what == "wall" && !is_atom(q.of))
    throw BuildError("unknown atom '" + q.of + "' for --of (known: hexa, " + known_atoms() + ")");

  // options that do not apply to what is built are errors, not silently ignored
  const std::string atom = q.what == "column" ? "triple-hexagonal" : (q.what == "wall" ? q.of : q.what);
  const std::string subject = q.what == "wall" ? "wall --of " + q.of : q.what;
  struct Applies {
    const char *option;
    bool applies;
    const char *to;
  };
  const Applies rules[] = {
      {"--cells", atom == "parallelepiped" || atom == "lego" || atom == "wedge",
       "parallelepiped, lego and wedge (also as a wall --of them)"},
      {"--angle", atom == "wedge", "wedge"},
      {"--thickness", atom == "wedge", "wedge"},
      {"--masses", atom == "helix", "helix (also as a wall --of helix)"},
      {"--prestress", atom != "slat", "atoms with prestressed links: every atom but the slat"},
      {"--blocks", q.what == "column", "column"},
      {"--rows", q.what == "wall", "wall"},
      {"--columns", q.what == "wall", "wall"},
      {"--of", q.what == "wall", "wall; a column is made of triple-hexagonal atoms"},
      {"--stagger", q.what == "wall", "wall"},
  };
  for (const Applies &r : rules)
    if (q.given.count(r.option) && !r.applies)
      throw BuildError(std::string(r.option) + " does not apply to " + subject + " (it is for " + r.to + ")");
  for (const char *o : {"--margin", "--extra-bonds", "--extra-specials"})
    if (q.given.count(o) && q.format != "data")
      throw BuildError(std::string(o) + " does not apply to --format " + q.format +
                       " (it is for data files, --format data)");
  if (q.given.count("--diameter") && q.format != "molecule")
    throw BuildError("--diameter does not apply to --format " + q.format +
                     " (it is for molecule files, --format molecule)");

  // the options whose range is in link lengths (--spacing)
  const double a = q.atom.spacing;
  const std::string links10 = "i.e. up to 10 link lengths --spacing";
  if (q.text.count("--gap"))
    q.wall.gap = number_in("--gap", q.text["--gap"], 0.0, 10.0 * a, false, false, "",
                           links10 + "; farther apart, atoms could not be cemented");
  else if (q.what == "column" || q.what == "wall")
    check_range("--gap", number_text(q.wall.gap) + " (the default)", q.wall.gap, 0.0, 10.0 * a, false,
                false, "", links10 + ": give --gap for a --spacing this small");
  if (q.text.count("--margin"))
    q.write.margin = number_in("--margin", q.text["--margin"], 0.0, 1000.0 * a, true, false, "",
                               "i.e. up to 1000 link lengths --spacing");
  if (q.text.count("--diameter"))
    q.write.diameter = number_in("--diameter", q.text["--diameter"], 0.0, 10.0 * a, true, false, "", links10);
  if (!q.given.count("--prestress")) q.atom.prestress = default_prestress(atom);
  q.atom.wedge_gap = q.wall.gap;
  if (q.coeffs.empty() && !q.given.count("--coeffs")) q.coeffs = q.output + ".coeffs";
  return q;
}

// "parallelepiped --cells 30 30 30", "wall of 5 x 6 triple-hexagonal atoms", ...
std::string build_name(const Request &q, const std::string &atom)
{
  std::string s;
  if (q.what == "column") s = "column of " + std::to_string(q.blocks) + " triple-hexagonal atoms";
  else if (q.what == "wall")
    s = "wall of " + std::to_string(q.wall.rows) + " x " + std::to_string(q.wall.columns) + " " + atom + " atoms";
  else s = atom;
  if (atom == "parallelepiped" || atom == "lego")
    s += " (--cells " + std::to_string(q.atom.nx) + " " + std::to_string(q.atom.ny) + " " +
        std::to_string(q.atom.nz) + ")";
  if (atom == "helix") s += " (--masses " + std::to_string(q.atom.helix_masses) + ")";
  return s;
}

}    // namespace

int run_cli(const std::vector<std::string> &args, std::ostream &out, std::ostream &err)
{
  if (!args.empty() && args[0] == "scene")
    return run_scene(std::vector<std::string>(args.begin() + 1, args.end()), out, err);
  if (!args.empty() && args[0] == "material")
    return run_material(std::vector<std::string>(args.begin() + 1, args.end()), out, err);
  if (!args.empty() && args[0] == "check")
    return run_check(std::vector<std::string>(args.begin() + 1, args.end()), out, err);
  return report_errors(err, [&]() -> int {
    Request q = parse(args);
    if (q.help) {
      out << usage();
      return 0;
    }
    q.write.gap = q.wall.gap;
    q.write.command = "cement-build";
    for (const auto &a : args) q.write.command += " " + a;
    const bool assembly = q.what == "column" || q.what == "wall";
    const std::string name = q.what == "column" ? "triple-hexagonal" : (q.what == "wall" ? q.of : q.what);
    const double copies = q.what == "column" ? q.blocks
        : (q.what == "wall" ? static_cast<double>(q.wall.rows) * q.wall.columns : 1.0);

    // 0. refused at once: what cannot fit, and outputs that cannot be written or name one file
    check_size(estimate_size(name, q.atom, copies), available_memory(), build_name(q, name));
    check_outputs({{"-o", q.output}, {"--coeffs", q.coeffs}});

    // 1. geometry and 2. links of the one atom everything is made of
    Atom atom = make_atom(name, q.atom);
    // its prestressed equilibrium: the one regular shape, at rest
    relax_in_frame(atom);
    // 3. check
    const AtomReport report = analyse_atom(atom);
    check_atom(atom, report);
    Atom result = atom;
    if (q.what == "column") {
      WallParams w = q.wall;
      w.rows = q.blocks;
      w.columns = 1;
      w.stagger = false;
      result = make_wall(atom, w);
      result.kind = "column of " + std::to_string(q.blocks) + " triple-hexagonal atoms";
    } else if (q.what == "wall") {
      result = make_wall(atom, q.wall);
      result.kind = "wall of " + std::to_string(q.wall.rows) + " x " + std::to_string(q.wall.columns) +
          " " + name + " atoms";
    }
    // 4. write, all files or none
    std::string text =
        q.format == "data" ? data_file_text(result, q.write) : molecule_file_text(result, q.write);
    write_files_atomically({{"-o", q.output, std::move(text)},
                            {"--coeffs", q.coeffs, coeff_file_text(result, q.write)}});
    if (!q.quiet) {
      out << describe(atom, report);
      if (assembly)
        out << result.kind << ": " << result.nmasses() << " masses, " << result.nlinks() << " links\n";
      out << "wrote " << q.output << " (" << q.format << ") and " << q.coeffs << "; cement bond type "
          << (q.write.cement_types > 0 ? std::to_string(cement_bond_type(result)) : std::string("none"))
          << "\n";
    }
    return 0;
  });
}

}    // namespace CementBuild
