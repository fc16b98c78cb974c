/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   lammps-cement builders: writers.
------------------------------------------------------------------------- */

#include "writer.h"

#include "assembly.h"
#include "network.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <climits>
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
  if (w.cement_types > 0 && a.cement.empty())
    s << ", " << a.types.size() + 1 << ".." << a.types.size() + w.cement_types
      << " reserved for cement (create_bonds, not written here)";
  else if (w.cement_types > 0)
    s << ", " << a.types.size() + 1 << " the " << a.cement.size()
      << " cement bonds written here (bond_style cement, r0 set), " << a.types.size() + 1 << ".."
      << a.types.size() + w.cement_types << " reserved for cement";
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
  if (!a.cement.empty() && w.cement_types == 0)
    throw BuildError("cement bonds need a cement bond type: --cement-types must be at least 1");
  s << a.nmasses() << " atoms\n" << a.nlinks() + a.cement.size() << " bonds\n1 atom types\n" << ntypes
    << " bond types\n";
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
  for (size_t n = 0; n < a.cement.size(); ++n)
    s << a.nlinks() + n + 1 << " " << cement_bond_type(a) << " " << a.cement[n].i + 1 << " "
      << a.cement[n].j + 1 << "\n";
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
  s << "variable cb_cement_bonds equal " << a.cement.size() << "    # written in the data file\n";
  double longest = 0.0;
  for (const LinkType &t : a.types) longest = std::max({longest, t.built, t.r0});
  s << "variable cb_max_length equal " << num(longest)
    << "    # longest link (the ghost cutoff must reach it)\n";
  // a link is listed once, first atom first: LAMMPS stores it there under newton_bond on, on
  // both atoms under newton_bond off
  std::vector<int> degree(a.nmasses(), 0), first(a.nmasses(), 0);
  for (const Link &l : a.links) {
    ++degree[l.i];
    ++degree[l.j];
    ++first[l.i];
  }
  auto most = [](const std::vector<int> &v) {
    return v.empty() ? 0 : *std::max_element(v.begin(), v.end());
  };
  s << "variable cb_max_links equal " << most(degree)
    << "    # most links at one mass (for extra/special/per/atom; extra/bond/per/atom under "
       "newton_bond off)\n";
  s << "variable cb_max_owned equal " << most(first)
    << "    # most links stored at one mass under newton_bond on (for extra/bond/per/atom)\n";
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
  for (const auto &v : a.vars) s << "variable " << v.first << " equal " << num(v.second) << "\n";
  // the sizes above may be read before create_box (bond_coeff may not): set cb_vars_only to 1
  // for that first include, as inputs/large_wall.in does
  s << "variable cb_vars_only index 0\n";
  s << "if \"${cb_vars_only} == 0\" then &\n";
  for (size_t t = 0; t < a.types.size(); ++t)
    s << "  \"bond_coeff " << t + 1 << (w.hybrid ? " viscoelastic " : " ") << coeff_args(a.types[t])
      << "\"" << (t + 1 < a.types.size() ? " &" : "") << "\n";
  return s.str();
}

namespace {

std::string quoted(const std::string &path)
{
  return "'" + path + "'";
}

// folder and file name of a path ("a/b" -> "a", "b"; "b" -> ".", "b"; "/b" -> "/", "b")
std::pair<std::string, std::string> split_path(const std::string &path)
{
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return {".", path};
  return {slash == 0 ? "/" : path.substr(0, slash), path.substr(slash + 1)};
}

std::string real_path(const std::string &path)
{
  char *r = ::realpath(path.c_str(), nullptr);
  if (!r) return std::string();
  std::string out(r);
  std::free(r);
  return out;
}

// remove a file if it is there; errors are of no interest (clean-up)
void remove_quietly(const std::string &path)
{
  if (!path.empty()) ::unlink(path.c_str());
}

}    // namespace

std::string resolve_output(const std::string &option, const std::string &path)
{
  const std::string who = option.empty() ? std::string("output") : option;
  if (path.empty()) throw BuildError(who + " needs a file name, got ''");
  const auto [dir, base] = split_path(path);
  if (base.empty() || base == "." || base == "..")
    throw BuildError("cannot write " + quoted(path) + " (" + who + "): it names a folder, not a file");
  struct stat st;
  if (::lstat(path.c_str(), &st) == 0) {
    if (S_ISLNK(st.st_mode)) {
      const std::string target = real_path(path);
      if (target.empty())
        throw BuildError("cannot write " + quoted(path) + " (" + who +
                         "): it is a symbolic link to nothing (" + std::strerror(errno) + ")");
      // the link is kept: the file it points to is the one replaced
      return resolve_output(option, target);
    }
    if (S_ISDIR(st.st_mode))
      throw BuildError("cannot write " + quoted(path) + " (" + who + "): it names a folder, not a file");
    if (!S_ISREG(st.st_mode))
      throw BuildError("cannot write " + quoted(path) + " (" + who +
                       "): it exists and is not a regular file (a device, fifo or socket is never "
                       "replaced)");
  } else if (errno != ENOENT && errno != ENOTDIR) {
    throw BuildError("cannot write " + quoted(path) + " (" + who + "): " + std::strerror(errno));
  }
  struct stat ds;
  if (::stat(dir.c_str(), &ds) != 0)
    throw BuildError("cannot write " + quoted(path) + " (" + who + "): its folder " + quoted(dir) +
                     (errno == ENOENT ? " does not exist" : std::string(": ") + std::strerror(errno)));
  if (!S_ISDIR(ds.st_mode))
    throw BuildError("cannot write " + quoted(path) + " (" + who + "): " + quoted(dir) +
                     " is not a folder");
  const std::string rdir = real_path(dir);
  if (rdir.empty())
    throw BuildError("cannot write " + quoted(path) + " (" + who + "): " + std::strerror(errno));
  return (rdir == "/" ? std::string() : rdir) + "/" + base;
}

void check_outputs(const std::vector<std::pair<std::string, std::string>> &option_paths)
{
  std::vector<std::string> canon;
  for (const auto &op : option_paths) canon.push_back(resolve_output(op.first, op.second));
  for (size_t i = 0; i < canon.size(); ++i)
    for (size_t j = i + 1; j < canon.size(); ++j) {
      bool same = canon[i] == canon[j];
      struct stat a, b;
      if (!same && ::stat(canon[i].c_str(), &a) == 0 && ::stat(canon[j].c_str(), &b) == 0)
        same = a.st_dev == b.st_dev && a.st_ino == b.st_ino;    // hard links
      if (same) {
        const auto &p = option_paths[i], &q = option_paths[j];
        throw BuildError(p.first + " " + quoted(p.second) + " and " + q.first + " " + quoted(q.second) +
                         " name the same file (" + canon[i] + "): one would overwrite the other; "
                         "give " + q.first + " another name");
      }
    }
}

void write_files_atomically(const std::vector<std::pair<std::string, std::string>> &files)
{
  std::vector<OutputFile> out;
  for (const auto &f : files) out.push_back({"", f.first, f.second});
  write_files_atomically(out);
}

void write_files_atomically(const std::vector<OutputFile> &files)
{
  std::vector<std::pair<std::string, std::string>> option_paths;
  for (size_t n = 0; n < files.size(); ++n)
    option_paths.emplace_back(files[n].option.empty() ? "output " + std::to_string(n + 1) : files[n].option,
                              files[n].path);
  check_outputs(option_paths);
  std::vector<std::string> targets, temps, backups;
  auto cleanup = [&]() {
    for (const auto &t : temps) remove_quietly(t);
    for (const auto &b : backups) remove_quietly(b);
  };
  const mode_t mask = ::umask(0);    // mkstemp makes 0600 files: give the usual 0666 & ~umask
  ::umask(mask);
  for (const auto &f : files) {
    const std::string target = resolve_output(f.option, f.path);
    targets.push_back(target);
    const auto db = split_path(target);
    std::string tmpl = db.first + "/." + db.second + ".tmpXXXXXX";
    std::vector<char> name(tmpl.begin(), tmpl.end());
    name.push_back('\0');
    const int fd = ::mkstemp(name.data());
    if (fd < 0) {
      const std::string why = std::strerror(errno);
      cleanup();
      throw BuildError("cannot write " + quoted(f.path) + ": " + why);
    }
    temps.emplace_back(name.data());
    ::fchmod(fd, 0666 & ~mask);
    const char *p = f.text.data();
    size_t left = f.text.size();
    bool ok = true;
    int err = 0;
    while (left > 0) {
      const ssize_t n = ::write(fd, p, left);
      if (n <= 0) {
        if (n < 0 && errno == EINTR) continue;
        err = n < 0 ? errno : ENOSPC;
        ok = false;
        break;
      }
      p += n;
      left -= static_cast<size_t>(n);
    }
    if (ok && ::fsync(fd) != 0) ok = false, err = errno;
    if (::close(fd) != 0 && ok) ok = false, err = errno;
    if (!ok) {
      cleanup();
      throw BuildError("cannot write " + quoted(f.path) + ": " + std::strerror(err));
    }
  }
  // the old files, kept (as hard links) until every rename has succeeded
  backups.assign(files.size(), std::string());
  std::vector<bool> existed(files.size(), false);
  for (size_t n = 0; n < files.size(); ++n) {
    struct stat st;
    if (::stat(targets[n].c_str(), &st) != 0) continue;
    existed[n] = true;
    const auto db = split_path(targets[n]);
    std::string tmpl = db.first + "/." + db.second + ".oldXXXXXX";
    std::vector<char> name(tmpl.begin(), tmpl.end());
    name.push_back('\0');
    const int fd = ::mkstemp(name.data());
    if (fd < 0) continue;
    ::close(fd);
    ::unlink(name.data());
    if (::link(targets[n].c_str(), name.data()) == 0) backups[n] = name.data();
  }
  for (size_t n = 0; n < files.size(); ++n) {
    if (std::rename(temps[n].c_str(), targets[n].c_str()) == 0) {
      temps[n].clear();
      continue;
    }
    const std::string why = std::strerror(errno);
    // undo: the old contents back, or no file if there was none; an old file that could not be
    // kept (a file system without hard links) is the one thing that cannot be undone: said so
    std::string lost;
    for (size_t m = 0; m < n; ++m) {
      if (!existed[m]) remove_quietly(targets[m]);
      else if (!backups[m].empty() && std::rename(backups[m].c_str(), targets[m].c_str()) == 0)
        backups[m].clear();
      else
        lost += (lost.empty() ? "" : ", ") + quoted(files[m].path);
    }
    cleanup();
    throw BuildError("cannot write " + quoted(files[n].path) + ": " + why +
                     (lost.empty() ? std::string() : " (and the older " + lost + " could not be kept)"));
  }
  for (const auto &b : backups) remove_quietly(b);
}

}    // namespace CementBuild
