#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only (lammps-cement, see LICENSE)
"""The lines of bond_style cement's machinery, by duty (doc/CONTRIBUTING.md, "The cement's
machinery by duty").

Usage: tools/machinery_lines.py [--lammps SRC] [--list]

Counts the lines (as wc -l) of the machinery's files: each function or struct of the sources
and kernels, with the comment block before it, under the duty it serves (DUTIES below); the
class declarations of the headers apart. A function that no duty names is listed as
"unassigned": give it a duty here. With --lammps SRC (a LAMMPS src/ folder) also the lines of
what does BPM's part of the same duties there: bond_bpm, bond_bpm_spring, fix_bond_history and
fix_store_local. --list prints each function's lines.
"""
import argparse
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
PACKAGE = os.path.join(HERE, "..", "lammps-package")
SOURCES = ["bond_cement.cpp", "bond_cement_impl.h", "cement_breaks.cpp", "fix_cement_history.cpp",
           "cement_set_report.cpp", "fix_cement_break_records.cpp", "kernels/cement_law.h",
           "kernels/cement_state.h"]
HEADERS = ["bond_cement.h", "cement_breaks.h", "fix_cement_history.h", "cement_set_report.h",
           "fix_cement_break_records.h"]
BPM = ["BPM/bond_bpm.cpp", "BPM/bond_bpm_spring.cpp", "fix_bond_history.cpp",
       "fix_store_local.cpp"]
BPM_HEADERS = ["BPM/bond_bpm.h", "BPM/bond_bpm_spring.h", "fix_bond_history.h",
               "fix_store_local.h"]

# duty: (what it is, whether BPM's styles have it, the functions and structs that serve it)
DUTIES = {
    "style": ("the style: the 4-zone law and its loop, bond_coeff, restart of the laws, "
              "write_data, single(), extract", True, """
        BondCement BondCement::BondCement BondCement::~BondCement BondCement::compute
        BondCement::begin_compute BondCement::after_passes BondCement::apply
        BondCement::store_state BondCement::allocate BondCement::check_history
        BondCement::settings BondCement::coeff BondCement::parse_law BondCement::parse_rest_length
        BondCement::parse_law_keywords BondCement::data_line BondCement::init_style
        BondCement::init_history BondCement::equilibrium_distance
        BondCement::write_restart_settings BondCement::write_restart BondCement::read_restart
        BondCement::write_data BondCement::rest_length BondCement::rest_length_of
        BondCement::single BondCement::extract BondCement::memory_usage BondCement::run_pass
        BondCement::eval BondCement::force_tail BondCement::law_general LawValues
        CementZones tent_area CementZonesPrepared cement_prepare cement_force cement_zone
        cement_zones_relative cement_break_distance cement_strength cement_break_energy CementLaw
        cement_rest_length cement_law_zones cement_law_force cement_law_break_distance
        cement_state_near_rest cement_next_state cement_state_stored cement_state_breaks
        cement_break_zone"""),
    "history": ("the per-bond history (rest length, state): rows per atom, exchange, restart",
                True, """
        BondCement::refresh_bond_state FixCementHistory::FixCementHistory
        FixCementHistory::~FixCementHistory FixCementHistory::memory_usage
        FixCementHistory::resize_pool FixCementHistory::reserve FixCementHistory::take_row
        FixCementHistory::release_row FixCementHistory::entries_of FixCementHistory::tidy
        FixCementHistory::tidy_all
        FixCementHistory::new_entry FixCementHistory::store FixCementHistory::store_state
        FixCementHistory::forget FixCementHistory::grow_arrays FixCementHistory::copy_arrays
        FixCementHistory::set_arrays FixCementHistory::pack_entries FixCementHistory::pack_exchange
        FixCementHistory::unpack_exchange FixCementHistory::pack_restart
        FixCementHistory::unpack_restart FixCementHistory::size_restart
        FixCementHistory::maxsize_restart FixCementHistory::post_neighbor
        FixCementHistory::pre_exchange FixCementHistory::post_run"""),
    "breaks": ("breaks and their records: type 0, special lists, counts, store/local and its "
               "dumps", True, """
        CementBreaks::CementBreaks CementBreaks::~CementBreaks CementBreaks::set_store_local
        CementBreaks::set_special_update CementBreaks::write_restart_settings
        CementBreaks::read_restart_settings CementBreaks::add_record_fix CementBreaks::init
        CementBreaks::init_special_update CementBreaks::break_bond
        FixCementBreakRecords::FixCementBreakRecords FixCementBreakRecords::init
        FixCementBreakRecords::end_of_step FixCementBreakRecords::release
        FixCementBreakRecords::memory_usage DumpAccess"""),
    "checks": ("checks BPM does not make: corrupt restart values, derived overflows, break "
               "distance against the ghost cutoff (far partners measured), hybrid partners, "
               "duplicate bonds, the history's values", False, """
        overflow_of BondCement::check_law BondCement::read_law BondCement::check_break_distances
        BondCement::measure_bonds measure_far_bonds FarBond BondCement::ghost_cutoff
        BondCement::check_hybrid_partners BondCement::check_set_rest_length
        BondCement::read_restart_settings FixCementHistory::check_states cement_state_valid"""),
    "data": ("the Cement Bonds sections of data files (BPM's history is not in them)", False, """
        FixCementHistory::section_name FixCementHistory::array_name FixCementHistory::import_rows
        FixCementHistory::import_data_sections FixCementHistory::written_here
        FixCementHistory::update_wd_section FixCementHistory::write_data_section_size
        FixCementHistory::write_data_section_pack FixCementHistory::write_data_section_keyword
        FixCementHistory::write_data_section ImportedBond"""),
    "set check": ("the set check (property P1)", False, """
        excluded CementSetReport::pair_force CementSetReport::pair_force_at
        CementSetReport::first_evaluation CementSetReport::report cement_law_reach
        cement_nodes_bonded_extension"""),
    "fast paths": ("the fast paths and the per-list state cache", False, """
        BondCement::refresh_fast_bonds BondCement::check_watched BondCement::prepare_fast_paths
        BondCement::off_fast_path cement_force_near_rest cement_nodes_first_at_or_beyond
        CementFastBond"""),
    "nodes": ("node laws and cement parameter files", False, """
        BondCement::read_file_entry cement_nodes_finalize cement_nodes_force cement_nodes_zone
        cement_zones_as_nodes CementNodes"""),
    "restart+": ("break counts, unreleased records and the minimize warning in restart files",
                 False, """
        CementBreaks::restart_values CementBreaks::unpack CementBreaks::restore
        FixCementHistory::write_restart FixCementHistory::restart CementBreaks::end_minimize"""),
    "other": ("stateless mode's counts, fix ground's foundation", False, """
        cement_state_separates cement_state_reassembles cement_anchor"""),
}
OWNER = {name: duty for duty, (_, _, names) in DUTIES.items() for name in names.split()}
START = re.compile(r"^(?:template\s*<[^>]*>\s*)?(?:(?:inline|static|constexpr|"
                   r"CEMENT_KERNEL_FUNCTION)\s+)*[\w:<>,\s*&]*?\*?([\w:~]+)\s*\(")
STRUCT = re.compile(r"^(?:struct|class)\s+(\w+)")


def lines_of(path):
    with open(path) as f:
        return f.read().splitlines()


def chunks(path):
    """(name, lines) of each top-level function or struct, with the lines before it since the
    previous one; (None, lines) for what follows the last"""
    out, count, name = [], 0, None
    for line in lines_of(path):
        count += 1
        if name is None and not line.startswith((" ", "\t")) and not line.rstrip().endswith(";"):
            m = START.match(line) or STRUCT.match(line)
            if m:
                name = m.group(1)
        if name is not None and line in ("}", "};"):
            out.append((name, count))
            count, name = 0, None
    out.append((None, count))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog=__doc__.split("\n\n", 1)[1])
    ap.add_argument("--lammps", help="a LAMMPS src/ folder, for BPM's lines")
    ap.add_argument("--list", action="store_true", help="each function's lines")
    o = ap.parse_args()
    if o.lammps:
        missing = [f for f in BPM + BPM_HEADERS if not os.path.isfile(os.path.join(o.lammps, f))]
        if missing:
            ap.error(f"--lammps {o.lammps}: not a LAMMPS src/ folder with the BPM package "
                     f"(no {missing[0]})")
    per_duty = {duty: 0 for duty in DUTIES}
    unassigned, outside = [], 0
    for f in SOURCES:
        for name, n in chunks(os.path.join(PACKAGE, f)):
            if name is None:
                outside += n
                continue
            duty = OWNER.get(name)
            if duty is None:
                unassigned.append((f, name, n))
                continue
            per_duty[duty] += n
            if o.list:
                print(f"  {f}: {name}: {n} ({duty})")
    headers = sum(len(lines_of(os.path.join(PACKAGE, f))) for f in HEADERS)
    total = sum(len(lines_of(os.path.join(PACKAGE, f))) for f in SOURCES + HEADERS)
    shared = sum(per_duty[d] for d, (_, bpm, _) in DUTIES.items() if bpm)
    for duty, (what, bpm, _) in DUTIES.items():
        print(f"{per_duty[duty]:6d}  {duty:10s} {'(BPM too) ' if bpm else ''}{what}")
    print(f"{shared:6d}  of which BPM's styles have the duty")
    print(f"{sum(per_duty.values()) - shared:6d}  of which they do not")
    print(f"{outside:6d}  outside functions (licence notices, includes)")
    for f, name, n in unassigned:
        print(f"{n:6d}  unassigned: {f}: {name}")
    print(f"{headers:6d}  the headers' class declarations ({len(HEADERS)} files)")
    print(f"{total:6d}  in all ({len(SOURCES) + len(HEADERS)} files)")
    if o.lammps:
        src = sum(len(lines_of(os.path.join(o.lammps, f))) for f in BPM)
        hdr = sum(len(lines_of(os.path.join(o.lammps, f))) for f in BPM_HEADERS)
        print(f"{src:6d}  LAMMPS: {' '.join(BPM)}")
        print(f"{hdr:6d}  LAMMPS: their headers")
    return 1 if unassigned else 0


if __name__ == "__main__":
    sys.exit(main())
