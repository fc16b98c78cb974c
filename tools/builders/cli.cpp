/* ----------------------------------------------------------------------
   lammps-cement builders: cement-build, geometry -> links -> check -> write.
------------------------------------------------------------------------- */

#include "cli.h"

#include "assembly.h"
#include "check.h"
#include "geometry.h"
#include "network.h"
#include "writer.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <ostream>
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
WHAT (assemblies, each atom its own molecule ID, bottom row first):
  column                --blocks N triple-hexagonal atoms stacked (default 3)
  wall                  --of hexa|lego|ATOM --rows R --columns C [--stagger]

Options (SI units; defaults in brackets):
  -o, --output FILE     file to write (required); FILE.coeffs is written next to it
  --format data|molecule                                            [data]
  --coeffs FILE         where to write the bond_coeff include file   [FILE.coeffs]
  --spacing A           link length a (edge, nearest neighbour, helix c)  [0.02]
  --mass M              mass of every point mass                     [0.01]
  --k K                 link stiffness (N/m)                         [500]
  --gamma G             link damping (N s/m)                         [0]
  --prestress P         struts (body diagonals, helix i-i+4) are P longer than built,
                        which puts the outer links under tension     [0.02; slat, helix 0]
  --cells NX NY NZ      cells of the parallelepiped / Lego           [4 2 2]
  --masses N            masses of the helix, 5..1000                 [100]
  --blocks N            atoms in a column                            [3]
  --rows R --columns C  atoms in a wall                              [2 x 3]
  --of NAME             atom of a wall: hexa (= triple-hexagonal), lego, ...   [lego]
  --gap G               clearance between neighbouring atoms         [0.002]
  --stagger             shift odd wall rows by half an atom (brick bond; not hexagonal)
  --cement-types N      bond types reserved after the link types for the cement  [1]
                        (0: no reserved type, and Bond Coeffs are written in the data file)
  --extra-bonds N       'extra bond per atom' headroom for cement bonds      [6]
  --extra-specials N    'extra special per atom' headroom                    [6]
  --margin M            box margin around the masses                 [2 a]
  --hybrid              bond_coeff lines name the viscoelastic sub-style (bond_style hybrid)
  --diameter D          molecule files: add Diameters (D) and Masses sections, for
                        atom_style hybrid bond sphere and fix pour (which needs them)
  --quiet               print nothing on success
  -h, --help            this text

Bond types: 1..n are the atom's links (listed in the files and on output), n+1.. are reserved
for cement bonds made in LAMMPS by create_bonds after the atoms have settled.
)";
}

namespace {

struct Request {
  std::string what, output, coeffs, format = "data", of = "lego";
  AtomParams atom;
  bool prestress_given = false;
  int blocks = 3;
  WallParams wall;
  WriteOptions write;
  bool quiet = false, help = false;
};

double to_double(const std::string &opt, const std::string &v)
{
  char *end = nullptr;
  errno = 0;
  const double d = std::strtod(v.c_str(), &end);
  if (v.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(d))
    throw BuildError(opt + " needs a number, got '" + v + "'");
  return d;
}

int to_int(const std::string &opt, const std::string &v)
{
  char *end = nullptr;
  errno = 0;
  const long n = std::strtol(v.c_str(), &end, 10);
  if (v.empty() || *end != '\0' || errno == ERANGE || n < -1000000000L || n > 1000000000L)
    throw BuildError(opt + " needs an integer, got '" + v + "'");
  return static_cast<int>(n);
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
  for (; i < args.size(); ++i) {
    const std::string &a = args[i];
    if (a == "-h" || a == "--help") q.help = true;
    else if (a == "-o" || a == "--output") q.output = value(a);
    else if (a == "--coeffs") q.coeffs = value(a);
    else if (a == "--format") q.format = value(a);
    else if (a == "--spacing") q.atom.spacing = to_double(a, value(a));
    else if (a == "--mass") q.atom.mass = to_double(a, value(a));
    else if (a == "--k") q.atom.k = to_double(a, value(a));
    else if (a == "--gamma") q.atom.gamma = to_double(a, value(a));
    else if (a == "--prestress") {
      q.atom.prestress = to_double(a, value(a));
      q.prestress_given = true;
    } else if (a == "--cells") {
      q.atom.nx = to_int(a, value(a));
      q.atom.ny = to_int(a, value(a));
      q.atom.nz = to_int(a, value(a));
    } else if (a == "--masses") q.atom.helix_masses = to_int(a, value(a));
    else if (a == "--blocks") q.blocks = to_int(a, value(a));
    else if (a == "--rows") q.wall.rows = to_int(a, value(a));
    else if (a == "--columns") q.wall.columns = to_int(a, value(a));
    else if (a == "--of") q.of = value(a);
    else if (a == "--gap") {
      q.wall.gap = to_double(a, value(a));
      if (!(q.wall.gap >= 0.0)) throw BuildError("--gap must be >= 0 (atoms would overlap), got " + args[i]);
    }
    else if (a == "--stagger") q.wall.stagger = true;
    else if (a == "--cement-types") q.write.cement_types = to_int(a, value(a));
    else if (a == "--extra-bonds") q.write.extra_bonds = to_int(a, value(a));
    else if (a == "--extra-specials") q.write.extra_specials = to_int(a, value(a));
    else if (a == "--margin") q.write.margin = to_double(a, value(a));
    else if (a == "--hybrid") q.write.hybrid = true;
    else if (a == "--diameter") {
      q.write.diameter = to_double(a, value(a));
      if (!(q.write.diameter > 0.0)) throw BuildError("--diameter must be a positive number, got " + args[i]);
    }
    else if (a == "--quiet") q.quiet = true;
    else if (!a.empty() && a[0] == '-') throw BuildError("unknown option '" + a + "' (see --help)");
    else if (q.what.empty()) q.what = a;
    else throw BuildError("unexpected argument '" + a + "' (one WHAT only, see --help)");
  }
  if (q.help) return q;
  if (q.what.empty()) throw BuildError("nothing to build: give an atom, 'column' or 'wall' (see --help)");
  if (q.output.empty()) throw BuildError("no output file: give -o FILE");
  if (q.format != "data" && q.format != "molecule")
    throw BuildError("--format must be 'data' or 'molecule', got '" + q.format + "'");
  if (q.write.cement_types < 0 || q.write.cement_types > 100)
    throw BuildError("--cement-types must be in [0, 100], got " + std::to_string(q.write.cement_types));
  if (q.write.extra_bonds < 0 || q.write.extra_specials < 0)
    throw BuildError("--extra-bonds and --extra-specials must be >= 0");
  if (!(q.write.margin >= 0.0)) throw BuildError("--margin must be >= 0");
  if (q.blocks < 1) throw BuildError("--blocks must be an integer >= 1, got " + std::to_string(q.blocks));
  if (q.write.diameter > 0.0 && q.format != "molecule")
    throw BuildError("--diameter is for molecule files (--format molecule)");
  if (q.of == "hexa") q.of = "triple-hexagonal";
  if (q.coeffs.empty()) q.coeffs = q.output + ".coeffs";
  return q;
}

}    // namespace

int run_cli(const std::vector<std::string> &args, std::ostream &out, std::ostream &err)
{
  try {
    Request q = parse(args);
    if (q.help) {
      out << usage();
      return 0;
    }
    q.write.gap = q.wall.gap;
    q.write.command = "cement-build";
    for (const auto &a : args) q.write.command += " " + a;

    // 1. geometry and 2. links of the one atom everything is made of
    const bool assembly = q.what == "column" || q.what == "wall";
    const std::string name = q.what == "column" ? "triple-hexagonal" : (q.what == "wall" ? q.of : q.what);
    if (!q.prestress_given) q.atom.prestress = default_prestress(name);
    Atom atom = make_atom(name, q.atom);
    // its prestressed equilibrium: the one regular shape, at rest
    relax(atom);
    move_to_origin(atom);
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
    const std::string text =
        q.format == "data" ? data_file_text(result, q.write) : molecule_file_text(result, q.write);
    write_files_atomically({{q.output, text}, {q.coeffs, coeff_file_text(result, q.write)}});
    if (!q.quiet) {
      out << describe(atom, report);
      if (assembly)
        out << result.kind << ": " << result.nmasses() << " masses, " << result.nlinks() << " links\n";
      out << "wrote " << q.output << " (" << q.format << ") and " << q.coeffs << "; cement bond type "
          << (q.write.cement_types > 0 ? std::to_string(cement_bond_type(result)) : std::string("none"))
          << "\n";
    }
    return 0;
  } catch (const BuildError &e) {
    err << "cement-build: error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception &e) {
    err << "cement-build: error: " << e.what() << "\n";
    return 1;
  }
}

}    // namespace CementBuild
