/* ----------------------------------------------------------------------
   lammps-cement builders: writers.
------------------------------------------------------------------------- */

#include "writer.h"

#include "assembly.h"
#include "network.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

namespace CementBuild {

namespace {

std::string num(double v)
{
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

std::string bond_type_comment(const Atom &a, const WriteOptions &w)
{
  std::ostringstream s;
  std::vector<int> count(a.types.size(), 0);
  for (const Link &l : a.links) ++count[l.type];
  s << "# bond types: 1.." << a.types.size() << " links inside the atoms (bond_style viscoelastic)";
  if (w.cement_types > 0)
    s << ", " << a.types.size() + 1 << ".." << a.types.size() + w.cement_types
      << " reserved for cement (create_bonds, not written here)";
  s << "\n";
  for (size_t t = 0; t < a.types.size(); ++t)
    s << "#   " << t + 1 << " " << a.types[t].name << ": " << count[t] << " links, built length "
      << num(a.types[t].built) << (a.types[t].prestressed ? ", prestressed strut" : "") << "\n";
  return s.str();
}

int nmolecules(const Atom &a)
{
  return a.molecule.empty() ? 0 : *std::max_element(a.molecule.begin(), a.molecule.end());
}

std::string coeff_args(const LinkType &t)
{
  return num(t.k) + " " + num(t.r0) + " " + num(t.gamma);
}

}    // namespace

int cement_bond_type(const Atom &a)
{
  return static_cast<int>(a.types.size()) + 1;
}

std::string data_file_text(const Atom &a, const WriteOptions &w)
{
  Vec3 lo = a.x.front(), hi = a.x.front();
  for (const Vec3 &p : a.x) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double m = w.margin > 0.0 ? w.margin : 2.0 * a.spacing;
  const int ntypes = static_cast<int>(a.types.size()) + w.cement_types;
  std::ostringstream s;
  s << "LAMMPS data file: " << a.kind << " from cement-build (lammps-cement), atom_style bond\n";
  s << "# " << w.command << "\n";
  s << "# " << a.nmasses() << " masses, " << a.nlinks() << " links, " << nmolecules(a)
    << " molecule IDs (one per atom of the paper)\n";
  s << bond_type_comment(a, w);
  if (w.cement_types > 0)
    s << "# bond coefficients: include the .coeffs file next to this file (no Bond Coeffs here, "
         "the cement types have another style)\n";
  s << "\n";
  s << a.nmasses() << " atoms\n" << a.nlinks() << " bonds\n1 atom types\n" << ntypes << " bond types\n";
  s << w.extra_bonds << " extra bond per atom\n" << w.extra_specials << " extra special per atom\n\n";
  s << num(lo[0] - m) << " " << num(hi[0] + m) << " xlo xhi\n";
  s << num(lo[1] - m) << " " << num(hi[1] + m) << " ylo yhi\n";
  s << num(lo[2] - m) << " " << num(hi[2] + m) << " zlo zhi\n\n";
  s << "Masses\n\n1 " << num(a.mass) << "\n\n";
  if (w.cement_types == 0) {
    s << "Bond Coeffs # " << (w.hybrid ? "hybrid" : "viscoelastic") << "\n\n";
    for (size_t t = 0; t < a.types.size(); ++t)
      s << t + 1 << (w.hybrid ? " viscoelastic " : " ") << coeff_args(a.types[t]) << "\n";
    s << "\n";
  }
  s << "Atoms # bond\n\n";
  for (int i = 0; i < a.nmasses(); ++i)
    s << i + 1 << " " << a.molecule[i] << " 1 " << num(a.x[i][0]) << " " << num(a.x[i][1]) << " "
      << num(a.x[i][2]) << "\n";
  s << "\nBonds\n\n";
  for (int n = 0; n < a.nlinks(); ++n)
    s << n + 1 << " " << a.links[n].type + 1 << " " << a.links[n].i + 1 << " " << a.links[n].j + 1
      << "\n";
  return s.str();
}

std::string molecule_file_text(const Atom &a, const WriteOptions &w)
{
  std::ostringstream s;
  s << "# LAMMPS molecule file: " << a.kind << " from cement-build (lammps-cement); "
    << w.command << "\n";
  s << bond_type_comment(a, w);
  s << "# use: molecule ID file; create_atoms 0 ... mol ID SEED rotate 0 0 0 1 (or fix pour)\n";
  s << "# special neighbours: the 1-2 pairs (the links) only, as special_bonds lj/coul 0 1 1 needs\n\n";
  s << a.nmasses() << " atoms\n" << a.nlinks() << " bonds\n\n";
  s << "Coords\n\n";
  for (int i = 0; i < a.nmasses(); ++i)
    s << i + 1 << " " << num(a.x[i][0]) << " " << num(a.x[i][1]) << " " << num(a.x[i][2]) << "\n";
  s << "\nTypes\n\n";
  for (int i = 0; i < a.nmasses(); ++i) s << i + 1 << " 1\n";
  s << "\nMolecules\n\n";
  for (int i = 0; i < a.nmasses(); ++i) s << i + 1 << " " << a.molecule[i] << "\n";
  if (w.diameter > 0.0) {
    s << "\nDiameters\n\n";
    for (int i = 0; i < a.nmasses(); ++i) s << i + 1 << " " << num(w.diameter) << "\n";
    s << "\nMasses\n\n";
    for (int i = 0; i < a.nmasses(); ++i) s << i + 1 << " " << num(a.mass) << "\n";
  }
  s << "\nBonds\n\n";
  for (int n = 0; n < a.nlinks(); ++n)
    s << n + 1 << " " << a.links[n].type + 1 << " " << a.links[n].i + 1 << " " << a.links[n].j + 1
      << "\n";
  // written here because LAMMPS's own generation also lists 1-3 and 1-4 neighbours, which in
  // a dense atom overflow any reasonable extra/special/per/atom
  std::vector<std::vector<int>> nb(a.nmasses());
  for (const Link &l : a.links) {
    nb[l.i].push_back(l.j + 1);
    nb[l.j].push_back(l.i + 1);
  }
  s << "\nSpecial Bond Counts\n\n";
  for (int i = 0; i < a.nmasses(); ++i) s << i + 1 << " " << nb[i].size() << " 0 0\n";
  s << "\nSpecial Bonds\n\n";
  for (int i = 0; i < a.nmasses(); ++i) {
    s << i + 1;
    for (int j : nb[i]) s << " " << j;
    s << "\n";
  }
  return s.str();
}

std::string coeff_file_text(const Atom &a, const WriteOptions &w)
{
  std::ostringstream s;
  s << "# bond coefficients of " << a.kind << " from cement-build (lammps-cement): include after "
       "bond_style viscoelastic" << (w.hybrid ? " (as a sub-style of bond_style hybrid)" : "")
    << "\n# " << w.command << "\n";
  s << bond_type_comment(a, w);
  s << "variable cb_link_types equal " << a.types.size() << "\n";
  s << "variable cb_cement_type equal " << (w.cement_types > 0 ? cement_bond_type(a) : 0) << "\n";
  s << "variable cb_bond_types equal " << a.types.size() + w.cement_types << "\n";
  s << "variable cb_masses equal " << a.nmasses() << "\n";
  s << "variable cb_links equal " << a.nlinks() << "\n";
  double longest = 0.0;
  for (const LinkType &t : a.types) longest = std::max({longest, t.built, t.r0});
  s << "variable cb_max_length equal " << num(longest)
    << "    # longest link (the ghost cutoff must reach it)\n";
  std::vector<int> degree(a.nmasses(), 0);
  for (const Link &l : a.links) {
    ++degree[l.i];
    ++degree[l.j];
  }
  s << "variable cb_max_links equal "
    << (degree.empty() ? 0 : *std::max_element(degree.begin(), degree.end()))
    << "    # most links at one mass (for extra/bond/per/atom, extra/special/per/atom)\n";
  s << "variable cb_prestress equal " << num(network_energy(a, positions(a)))
    << "    # elastic energy at rest\n";
  s << "variable cb_molecules equal " << nmolecules(a) << "\n";
  s << "variable cb_mass equal " << num(a.mass) << "\n";
  s << "variable cb_spacing equal " << num(a.spacing) << "\n";
  const Pitch pt = wall_pitch(a, w.gap);
  s << "variable cb_gap equal " << num(w.gap) << "\n";
  s << "variable cb_pitch_x equal " << num(pt.x) << "\n";
  s << "variable cb_pitch_y equal " << num(pt.y) << "\n";
  s << "variable cb_pitch_z equal " << num(pt.z) << "\n";
  // the sizes above may be read before create_box (bond_coeff may not): set cb_vars_only to 1
  // for that first include, as inputs/large_wall.in does
  s << "variable cb_vars_only index 0\n";
  s << "if \"${cb_vars_only} == 0\" then &\n";
  for (size_t t = 0; t < a.types.size(); ++t)
    s << "  \"bond_coeff " << t + 1 << (w.hybrid ? " viscoelastic " : " ") << coeff_args(a.types[t])
      << "\"" << (t + 1 < a.types.size() ? " &" : "") << "\n";
  return s.str();
}

void write_files_atomically(const std::vector<std::pair<std::string, std::string>> &files)
{
  std::vector<std::string> temps;
  auto cleanup = [&]() {
    for (const auto &t : temps) std::remove(t.c_str());
  };
  for (const auto &f : files) {
    const std::string &path = f.first;
    if (path.empty()) {
      cleanup();
      throw BuildError("empty output path");
    }
    const auto slash = path.find_last_of('/');
    const std::string dir = slash == std::string::npos ? "." : (slash == 0 ? "/" : path.substr(0, slash));
    const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
    if (base.empty()) {
      cleanup();
      throw BuildError("cannot write '" + path + "': it names a folder, not a file");
    }
    std::string tmpl = dir + "/." + base + ".tmpXXXXXX";
    std::vector<char> name(tmpl.begin(), tmpl.end());
    name.push_back('\0');
    const int fd = mkstemp(name.data());
    if (fd < 0) {
      const std::string why = std::strerror(errno);
      cleanup();
      throw BuildError("cannot write '" + path + "': " + why);
    }
    temps.emplace_back(name.data());
    const mode_t mask = ::umask(0);    // mkstemp makes 0600 files: give the usual 0666 & ~umask
    ::umask(mask);
    ::fchmod(fd, 0666 & ~mask);
    const char *p = f.second.data();
    size_t left = f.second.size();
    bool ok = true;
    while (left > 0) {
      const ssize_t n = ::write(fd, p, left);
      if (n <= 0) {
        if (n < 0 && errno == EINTR) continue;
        ok = false;
        break;
      }
      p += n;
      left -= static_cast<size_t>(n);
    }
    if (ok && ::fsync(fd) != 0) ok = false;
    const std::string why = std::strerror(errno);
    if (::close(fd) != 0) ok = false;
    if (!ok) {
      cleanup();
      throw BuildError("cannot write '" + path + "': " + why);
    }
  }
  for (size_t n = 0; n < files.size(); ++n) {
    if (std::rename(temps[n].c_str(), files[n].first.c_str()) != 0) {
      const std::string why = std::strerror(errno);
      cleanup();
      throw BuildError("cannot write '" + files[n].first + "': " + why);
    }
  }
}

}    // namespace CementBuild
