set terminal pngcairo size 1050,500 font ",10"
# the picture of doc/scenes.md, "The dry-stone wall": frames of inputs/dry_stone_wall.in (run the
# five commands of that section first); from the repository root: gnuplot doc/img/dry_stone_wall.gp
set output "doc/img/dry_stone_wall.png"
set multiplot layout 2,3 margins 0,1,0,0.92 spacing 0,0.08
unset border; unset tics; unset key; unset colorbox
set size ratio -1
set xrange [230:830]
set yrange [140:560]
d="inputs/out/dry_stone_wall/"
set title "dry-stone wall, 0 s (after the settle)"
plot d."frame.006000.png" binary filetype=png with rgbimage
set title "dry-stone wall, 0.2 s"
plot d."frame.010000.png" binary filetype=png with rgbimage
set title "dry-stone wall, 0.45 s"
plot d."frame.015000.png" binary filetype=png with rgbimage
set title "dry-stone wall, 1.45 s"
plot d."frame.035000.png" binary filetype=png with rgbimage
set title "cemented (Figure 15) with friction, 1.5 s"
plot "inputs/out/cemented_friction/frame.030000.png" binary filetype=png with rgbimage
set title "dry-stone wall on ice, 0.2 s after its settle"
plot "inputs/out/dsw_ice_still/frame.010000.png" binary filetype=png with rgbimage
unset multiplot
