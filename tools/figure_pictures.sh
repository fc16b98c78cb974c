#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only (lammps-cement, see LICENSE)
# The pictures of one of the paper's figures (Luciani & Godard 1997, Figures 11 to 15): the
# panels side by side and an animation, from the scene script's own `dump image` frames.
#
#   tools/figure_pictures.sh [--t-strike S] [--keep DIR] FIG [OUTDIR] [-- -var NAME VALUE ...]
#
#   FIG      11, 12, 13 (the columns: inputs/fig11.in .. fig13.in) or 14, 15 (the walls:
#            inputs/fig14_hexa_wall.in, inputs/fig15_lego_wall.in)
#   OUTDIR   where figNN_panels.png and figNN.gif go (default doc/img)
#   --t-strike S  the strike's length (s) instead of the one the paper's last panel needs; panels
#            after the run's end are then left out, with a warning (a quick test uses it)
#   --keep DIR    keep the run (frames, log.lammps, track.dump) in DIR, a new or empty folder
#            (default: a temporary folder, removed at the end)
#   -- ...   further arguments for LAMMPS (e.g. -- -var cement fig13)
#
# After `source build/lammps.env` (it gives $LMP, and cement-build on PATH; or CEMENT_BUILD=path
# of cement-build); needs ImageMagick (convert, montage, identify) and gifsicle (tools/setup.sh
# installs them). One LAMMPS process on one rank, run from the repository root.
#
# How the frames are chosen (doc/scenes.md, "The figures beside the paper"): the paper's unit is
# one image = 1/25 s. The scene writes a frame every 1/100 s (FRAMES_PER_IMAGE = 4 per paper
# image) and a track of every mass at the same times (-var track, tools/scene_outcome.py); the
# impact is the first of those times at which the pendulum bob (the projectile) is within its
# bumper's reach of a mass of the column (the wall). That frame is the paper's first panel image
# (Figure 11: image 76, 12: 70, 13: 75; the walls: image 0), and image I is the frame
# (I - first) x 0.04 s later. The animation has one frame every 0.04 s (the impact's frame among
# them) from the release to the end, at 25 per second: real time (if the GIF would pass
# GIF_MAX_BYTES, default 1.5 MB: smaller, then every other image shown twice as long). All
# frames are cropped to the same rectangle (the union of what they show): the camera stays still.
# The view is the scene's dump image view (variables frames_theta, frames_phi, frames_zoom), set
# per figure below; if a mass of the column (wall) leaves it, the run is made once more at the
# zoom that holds them all (computed from the track; not if you set frames_zoom yourself).
#
# Writes OUTDIR/figNN_panels.png and OUTDIR/figNN.gif whole (a hidden file beside each, then
# renamed) and prints one line: PICTURES figure NN impact_s T panels IMAGE@TIME... zoom Z ...
# (times in s from the release of the pendulum, the launch of the projectile). Each figure takes
# 15 s to 1.5 min on one core (doc/scenes.md, "The figures beside the paper").
set -euo pipefail

REPO=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
IMAGE_S=0.04              # the paper's image: 1/25 s
FRAMES_PER_IMAGE=4        # our frames per paper image (the impact is placed to 1/100 s)
FRAME_S=0.01              # = IMAGE_S / FRAMES_PER_IMAGE
GIF_WIDTH=${GIF_WIDTH:-400}            # pixels
GIF_MAX_BYTES=${GIF_MAX_BYTES:-1500000}
PANEL_ROW_PX=1600         # the panels' picture is at most this wide
PANEL_HEIGHT_PX=1000      # and about this high
LABEL_PX=40               # a panel's label (two lines)

say() { printf '[figure_pictures] %s\n' "$*" >&2; }
die() { printf '[figure_pictures] ERROR: %s\n' "$*" >&2; exit 1; }
usage() { sed -n '2,/^set -euo/p' "${BASH_SOURCE[0]}" | sed '$d' | sed 's/^# \{0,1\}//'; }

t_strike="" keep="" fig="" outdir="" extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    -h|--help) usage; exit 0 ;;
    --t-strike) [ $# -ge 2 ] || die "--t-strike needs a value (seconds)"; t_strike=$2; shift 2 ;;
    --keep) [ $# -ge 2 ] || die "--keep needs a folder"; keep=$2; shift 2 ;;
    --) shift; extra=("$@"); break ;;
    -*) die "unknown option '$1' (allowed: --t-strike S, --keep DIR, --help)" ;;
    *) if [ -z "$fig" ]; then fig=$1; elif [ -z "$outdir" ]; then outdir=$1
       else die "too many arguments: '$1' (usage: figure_pictures.sh [options] FIG [OUTDIR])"; fi
       shift ;;
  esac
done
[ -n "$fig" ] || { usage >&2; die "no figure given (11, 12, 13, 14 or 15)"; }
outdir=${outdir:-$REPO/doc/img}

# per figure: the script, the paper's first panel image, the panels (the paper's image numbers;
# the walls: ours, from the impact, as far apart as the paper's), the strike's length (s: the
# columns, the last panel + 1 s, as the bob touches ~0.3 s after its release; the walls, the
# last panel + 0.2 s, Figure 15 its scene's 1.5 s) and the frames' view (the scene's, or wider
# for Figures 12 and 13, from higher for Figure 14, where the wall slides and turns on the ground)
view=()
case "$fig" in
  11) script=inputs/fig11.in;           first=76; panels="76 83 86 91 96 250"; strike=8.0 ;;
  12) script=inputs/fig12.in;           first=70; panels="70 95 190";          strike=5.8
      view=(-var frames_zoom 0.75) ;;  # its pieces slide off the scene's view: a wider one
  13) script=inputs/fig13.in;           first=75; panels="75 83 102 199";      strike=6.0
      view=(-var frames_zoom 0.85) ;;  # (its pieces slide 0.7 m both ways)
  14) script=inputs/fig14_hexa_wall.in; first=0;  panels="0 5 10 15";          strike=1.2   # 5/25 s apart; the class is judged over 0.6 s (the GIF shows the fall at ~1 s)
      view=(-var frames_theta 40 -var frames_phi -75) ;;
  15) script=inputs/fig15_lego_wall.in; first=0;  panels="0 3 6 9 12 15 18 21"; strike=1.5 ;; # 3/25 s apart
  *) die "unknown figure '$fig' (allowed: 11, 12, 13, 14, 15)" ;;
esac

number='^([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?$'
if [ -n "$t_strike" ]; then
  [[ "$t_strike" =~ $number ]] || die "--t-strike '$t_strike' is not a number of seconds"
  partial=1
else
  t_strike=$strike partial=0
fi
builder=${CEMENT_BUILD:-$(command -v cement-build || echo build/cement-build)}

[ -n "${LMP:-}" ] || die "LMP is not set: source build/lammps.env first (tools/setup.sh writes it)"
[ -x "$LMP" ] || die "LMP=$LMP is not an executable"
for tool in convert montage identify gifsicle python3; do
  command -v "$tool" >/dev/null || die "$tool is not installed (tools/setup.sh installs imagemagick and gifsicle)"
done
mkdir -p "$outdir" || die "cannot make the folder $outdir"
[ -w "$outdir" ] || die "cannot write into $outdir"
font=() fonts=""  # (read whole: `convert -list font | grep -q` dies of SIGPIPE under pipefail)
fonts=$(convert -list font 2>/dev/null || true)
if grep -q 'Font: DejaVu-Sans$' <<<"$fonts"; then font=(-font DejaVu-Sans); fi

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
run=${keep:-$tmp/run}
mkdir -p "$run" || die "cannot make the folder $run"
run=$(cd "$run" && pwd)
if ls "$run"/frame.*.png >/dev/null 2>&1; then
  die "$run holds the frames of an earlier run: give --keep an empty or new folder"
fi

# the run; then, from its track, whether the column's (wall's) masses stayed in the frames' view
# (dump image is orthographic: a mass's pixel is linear in its position): if not, once more with
# the zoom that fits them all (unless the user set frames_zoom)
start=$(date +%s)
fit=() zoom=""
for attempt in 1 2; do
  say "figure $fig: $LMP -in $script, strike $t_strike s, a frame every $FRAME_S s (into $run)${fit[*]:+, ${fit[*]}}"
  # plotter true: no history plot; the scene writes its frames, track and log into $run. (A -var
  # given twice: the first one counts; so the user's come first, then the fit, the view, the builder.)
  if ! (cd "$REPO" && "$LMP" -in "$script" -var frames "$FRAME_S" -var track "$FRAME_S" \
          -var t_strike "$t_strike" -var out "$run" -var plotter true -screen none -log none \
          "${extra[@]}" "${fit[@]}" "${view[@]}" -var builder "$builder" >"$tmp/lammps.out" 2>&1); then
    tail -n 20 "$tmp/lammps.out" >&2
    [ -f "$run/log.lammps" ] && grep -m1 -B2 'ERROR' "$run/log.lammps" >&2
    die "the LAMMPS run of $script failed"
  fi
  ls "$run"/frame.*.png >/dev/null 2>&1 || die "the run wrote no frames into $run"

  # Which frames: the impact, the panels, the animation (python: the track, the TRACK line and
  # the dump image command of log.lammps); and the zoom at which the scene fits its view
  python3 -B - "$REPO/tools" "$run" "$first" "$panels" "$IMAGE_S" "$FRAMES_PER_IMAGE" "$partial" "$tmp" <<'EOF'
import glob, math, os, re, sys
tools, run, first, panels, image_s, per_image, partial, tmp = sys.argv[1:]
first, image_s, per_image, partial = int(first), float(image_s), int(per_image), partial == "1"
panels = [int(p) for p in panels.split()]
sys.path.insert(0, tools)
import scene_outcome as so

def fail(msg):
    sys.stderr.write("[figure_pictures] ERROR: " + msg + "\n")
    sys.exit(1)

meta = so.read_meta(os.path.join(run, "log.lammps"))
t0, reach, dt = meta["t0_s"], meta["reach_m"], float(meta["dt_s"])
snaps = so.read_track(os.path.join(run, "track.dump"))
hit = so.impact_time(snaps, reach)
if hit is None:
    fail("the impactor never comes within its reach of a mass: no impact in this run (longer --t-strike?)")
# the time of each frame: its step (the file name) times the timestep, from the release
frames = []
for f in glob.glob(os.path.join(run, "frame.*.png")):
    m = re.search(r"frame\.(\d+)\.png$", f)
    frames.append((int(m.group(1)) * dt - t0, f))
frames = sorted(x for x in frames if x[0] > -1e-9)
t_hit = hit - t0
tol = 0.5 * image_s / per_image
def nearest(t):
    best = min(frames, key=lambda x: abs(x[0] - t))
    return best if abs(best[0] - t) <= tol else None
k = nearest(t_hit)
if k is None:
    fail(f"no frame at the impact (t = {t_hit:.3f} s after the release)")
t_imp = k[0]
out = []
for p in panels:
    fr = nearest(t_imp + (p - first) * image_s)
    if fr is None:
        msg = f"image {p} ({t_imp + (p - first) * image_s:.2f} s) is after the run's end ({frames[-1][0]:.2f} s)"
        if not partial:
            fail(msg + ": the scene stopped early?")
        sys.stderr.write("[figure_pictures] warning: " + msg + ": left out\n")
        continue
    out.append((p, fr[0], fr[1]))
with open(os.path.join(tmp, "panels.txt"), "w") as f:
    for p, t, fn in out:
        f.write(f"{p}\t{t:.2f}\t{t - t_imp:+.2f}\t{fn}\n")
# the animation: every paper image from the release to the end, in phase with the impact
gif = []
j = -int((t_imp + 1e-9) // image_s)
while t_imp + j * image_s <= frames[-1][0] + tol:
    fr = nearest(t_imp + j * image_s)
    if fr is not None:
        gif.append(fr[1])
    j += 1
with open(os.path.join(tmp, "gif.txt"), "w") as f:
    f.write("\n".join(gif) + "\n")
with open(os.path.join(tmp, "impact.txt"), "w") as f:
    f.write(f"{t_imp:.2f}\n")

# the view (LAMMPS Image::view_params, orthographic): centre = the box's fraction c at the dump
# command (the box of the track's first snapshot, the same step), pixel = maxdel / (height zoom)
# with maxdel = 2 x the box's largest side; a mass's pixel offset from the picture's centre is
# (camRight . d, camUp . d) / pixel. The zoom that keeps every mass of the column (wall), the
# impactor left out, at least 16 px inside the picture:
dump = None
with open(os.path.join(run, "log.lammps")) as f:
    for line in f:
        if line.startswith("dump pics ") and "$" not in line:
            dump = line.split()
def values(key, n):
    k = dump.index(key)
    return [float(x) for x in dump[k + 1:k + 1 + n]]
fit, used = "ok", "?"
if dump and all(key in dump for key in ("zoom", "size", "view", "center")) \
        and dump[dump.index("center") + 1] == "s":
    (zoom,), (width, height), (theta, phi) = values("zoom", 1), values("size", 2), values("view", 2)
    used = f"{zoom:g}"
    c = [float(x) for x in dump[dump.index("center") + 2:dump.index("center") + 5]]
    box = []
    with open(os.path.join(run, "track.dump")) as f:
        for line in f:
            if line.startswith("ITEM: BOX BOUNDS"):
                box = [[float(x) for x in next(f).split()[:2]] for _ in range(3)]
                break
    ctr = [box[a][0] + c[a] * (box[a][1] - box[a][0]) for a in range(3)]
    th, ph = math.radians(theta), math.radians(phi)
    cam = [math.sin(th) * math.cos(ph), math.sin(th) * math.sin(ph), math.cos(th)]
    def cross(a, b):
        return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
    def unit(a):
        n = math.sqrt(sum(x * x for x in a))
        return [x / n for x in a]
    right = unit(cross([0.0, 0.0, 1.0], cam))
    up = unit(cross(cam, right))
    pixel = 2 * max(b[1] - b[0] for b in box) / (height * zoom)
    dx = dy = 0.0
    for s in snaps:
        for pts in s.mol_pos.values():
            for (_, x, y, z) in pts:
                d = (x - ctr[0], y - ctr[1], z - ctr[2])
                dx = max(dx, abs(sum(right[a] * d[a] for a in range(3))))
                dy = max(dy, abs(sum(up[a] * d[a] for a in range(3))))
    scale = min((width / 2 - 16) * pixel / max(dx, 1e-12), (height / 2 - 16) * pixel / max(dy, 1e-12))
    if scale < 1:
        fit = f"{math.floor(zoom * scale * 1000) / 1000:g}"
with open(os.path.join(tmp, "fit.txt"), "w") as f:
    f.write(fit + "\n")
with open(os.path.join(tmp, "zoom.txt"), "w") as f:
    f.write(used + "\n")
EOF
  zoom=$(cat "$tmp/fit.txt")
  [ "$zoom" != ok ] || break
  if [ "$attempt" -eq 2 ] || [[ " ${extra[*]} " == *" frames_zoom "* ]]; then
    say "warning: the scene leaves the frames' view (it fits at -var frames_zoom $zoom)"
    break
  fi
  say "the scene leaves the frames' view: once more at -var frames_zoom $zoom"
  fit=(-var frames_zoom "$zoom")
  rm -f "$run"/frame.*.png
done
ran=$(( $(date +%s) - start ))
impact=$(cat "$tmp/impact.txt")
mapfile -t gif_frames <"$tmp/gif.txt"
[ -s "$tmp/panels.txt" ] || die "no panel to draw"

# the one rectangle that holds what every chosen frame shows (white background trimmed), + 12 px
mapfile -t panel_files < <(cut -f4 "$tmp/panels.txt")
clip=""
read -r crop clip < <(identify -format '%@ %w %h\n' "${gif_frames[@]}" "${panel_files[@]}" | awk '
  { split($1, g, /[x+]/); w = g[1]; h = g[2]; x = g[3]; y = g[4]; W = $2; H = $3
    if (w <= 1 || h <= 1) next
    if (n++ == 0 || x < x0) x0 = x; if (n == 1 || y < y0) y0 = y
    if (n == 1 || x + w > x1) x1 = x + w; if (n == 1 || y + h > y1) y1 = y + h }
  END { if (n == 0) exit 1; m = 12
        clip = (x0 <= 0 ? "left," : "") (x1 >= W ? "right," : "") (y0 <= 0 ? "top," : "") (y1 >= H ? "bottom," : "")
        x0 = (x0 > m) ? x0 - m : 0; y0 = (y0 > m) ? y0 - m : 0
        x1 = (x1 + m < W) ? x1 + m : W; y1 = (y1 + m < H) ? y1 + m : H
        printf "%dx%d+%d+%d %s\n", x1 - x0, y1 - y0, x0, y0, clip }') || true
[ -n "$crop" ] || die "the frames are empty (nothing drawn)"
if [ -n "$clip" ]; then
  say "warning: the scene reaches the frames' edge (${clip%,}): parts of it leave the view (the impactor" \
      "flying off is harmless; else widen it: -- -var frames_zoom Z, smaller than the view's zoom)"
fi
crop_w=${crop%%x*} crop_h=${crop#*x}; crop_h=${crop_h%%+*}

# a file of OUTDIR written whole: into a hidden file beside it, then renamed
partials=()
put() { # src dest
  local part; part="$(dirname "$2")/.$(basename "$2").partial.$$"
  partials+=("$part")
  if ! { cp "$1" "$part" && mv -f "$part" "$2"; }; then die "cannot write $2"; fi
}
trap 'rm -rf "$tmp"; rm -f "${partials[@]}"' EXIT

# the panels: the same crop, each labelled with the paper's image number and its time. The grid
# (panels per row: a divisor of their number) with the most panels per row that shows them at
# least 90 % as large as the best grid, at most at the frames' own size, in at most
# PANEL_ROW_PX x PANEL_HEIGHT_PX (a label is ~LABEL_PX high)
npanels=$(wc -l <"$tmp/panels.txt")
read -r tile_x tile_y scale < <(awk -v n="$npanels" -v w="$crop_w" -v h="$crop_h" -v W="$PANEL_ROW_PX" \
    -v H="$PANEL_HEIGHT_PX" -v lab="$LABEL_PX" 'BEGIN {
  best = -1
  for (tx = n; tx >= 1; tx--) {
    if (n % tx) continue
    ty = n / tx; s = W / (tx * (w + 12)); t = (H - ty * lab) / (ty * (h + 8))
    if (t < s) s = t; if (s > 1) s = 1
    sc[tx] = s; if (s > best) best = s
  }
  for (tx = n; tx >= 1; tx--) if (!(n % tx) && sc[tx] >= 0.9 * best) break
  printf "%d %d %.4f\n", tx, n / tx, sc[tx] }')
panel_w=$(awk -v w="$crop_w" -v s="$scale" 'BEGIN { printf "%d", w * s }')
montage_args=()
while IFS=$'\t' read -r img t rel file; do
  convert "$file" -crop "$crop" +repage -resize "${panel_w}x" "$tmp/panel_$img.png"
  if [ "$fig" -le 13 ]; then label="image $img\nt = $t s ($rel s)"; else label="image +$img\nt = $t s"; fi
  montage_args+=(-label "$label" "$tmp/panel_$img.png")
done <"$tmp/panels.txt"
montage "${font[@]}" -pointsize 15 -background white "${montage_args[@]}" -tile "${tile_x}x${tile_y}" \
        -geometry +6+4 -depth 8 "$tmp/panels.png" || die "montage failed"
convert "$tmp/panels.png" +dither -colors 64 "PNG8:$tmp/panels8.png"   # a palette: 1/4 of the bytes
put "$tmp/panels8.png" "$outdir/fig${fig}_panels.png"

# the animation: each frame cropped, resized, made a GIF; gifsicle joins them (64 colours, -O3).
# Its width: GIF_WIDTH, wider for a crop more than twice as wide as high (then GIF_WIDTH/2 high,
# up to 600 px wide), never wider than the crop. If too big: 80 %, then every other image (each
# shown twice as long: still real time), then 60 %; a try whose size, scaled from the first
# (bytes ~ width^2 x frames), would exceed GIF_MAX_BYTES by more than 5 % is skipped
gif_w=$(awk -v w="$crop_w" -v h="$crop_h" -v g="$GIF_WIDTH" 'BEGIN {
  x = g; if (w > 2 * h) x = g / 2 * w / h; if (x > 600) x = 600; if (x > w) x = w; printf "%d", x }')
make_gif() { # width stride -> $tmp/anim.gif
  local w=$1 stride=$2 i=0 f small=()
  rm -f "$tmp"/g_*.gif
  for f in "${gif_frames[@]}"; do
    if [ $((i % stride)) -eq 0 ]; then
      convert "$f" -crop "$crop" +repage -resize "${w}x" +dither -colors 64 "$tmp/g_$(printf %05d "$i").gif"
      small+=("$tmp/g_$(printf %05d "$i").gif")
    fi
    i=$((i + 1))
  done
  gifsicle -O3 --colors 64 --loopcount=forever --delay $((4 * stride)) "${small[@]}" >"$tmp/anim.gif" 2>"$tmp/gifsicle.err" \
    || { cat "$tmp/gifsicle.err" >&2; die "gifsicle failed"; }
}
bytes=0 width=0 stride=0 first_bytes=0
for try in "100 1" "80 1" "100 2" "80 2" "60 2"; do
  read -r pct stride <<<"$try"
  width=$(( gif_w * pct / 100 ))
  if [ "$first_bytes" -gt 0 ] && [ "$pct" -gt 60 ] && \
     [ $(( first_bytes * pct * pct / 10000 / stride )) -gt $(( GIF_MAX_BYTES * 105 / 100 )) ]; then
    continue
  fi
  make_gif "$width" "$stride"
  bytes=$(stat -c %s "$tmp/anim.gif")
  [ "$first_bytes" -gt 0 ] || first_bytes=$bytes
  [ "$bytes" -le "$GIF_MAX_BYTES" ] && break
  say "GIF of ${width} px, every ${stride} image(s): $bytes bytes > $GIF_MAX_BYTES, trying smaller"
done
[ "$bytes" -le "$GIF_MAX_BYTES" ] || say "warning: the GIF stays above $GIF_MAX_BYTES bytes ($bytes)"
put "$tmp/anim.gif" "$outdir/fig$fig.gif"

took=$(( $(date +%s) - start ))
panel_list=$(awk -F'\t' '{ printf "%s%s@%s", (NR > 1 ? " " : ""), $1, $2 }' "$tmp/panels.txt")
# the run's end, from its SUMMARY line: broken cement bonds and fragments
outcome=$(awk '/^SUMMARY / { for (i = 1; i < NF; i++) { if ($i == "broken_bonds") b = $(i + 1) "/" $(i + 3)
                                                       if ($i == "fragments") f = $(i + 1) } }
               END { printf "broken_bonds %s fragments %s", b, f }' "$run/log.lammps")
echo "PICTURES figure $fig impact_s $impact panels $panel_list zoom $(cat "$tmp/zoom.txt") grid ${tile_x}x$tile_y gif_frames $(( (${#gif_frames[@]} + stride - 1) / stride )) gif_width $width gif_every $stride gif_bytes $bytes crop $crop run_s $ran total_s $took t_strike_s $t_strike $outcome"
say "wrote $outdir/fig${fig}_panels.png and $outdir/fig$fig.gif"
