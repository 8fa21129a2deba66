# The tail lobe's fit against GGX (docs/materials.md, "Smooth metals: the tail lobe"):
# scripts/fit-specular-tail.py --plot-data DIR writes DIR/tail-R.dat (theta_h in degrees, GGX,
# one lobe, two lobes, in units of F0 E / pi at normal view); then
#     gnuplot -e "data='DIR'" scripts/plot-specular-tail.gp
# draws docs/images/specular-tail-fit.png (log scale: GGX's tail spans six orders of magnitude).
if (!exists("data")) data = "build/specular-tail"
if (!exists("output")) output = "docs/images/specular-tail-fit.png"
set terminal pngcairo size 960,420 font "sans,10"
set output output
set multiplot layout 1,3 title "Specular lobe along the normal view: GGX (three.js), 1 classic lobe, 2 lobes (F0 E / pi units)"
set logscale y
set format y "10^{%L}"
set yrange [1e-4:1e3]
set xrange [0:40]
set xlabel "half-vector angle theta_h (degrees)"
set grid
set key top right
do for [r in "0.15 0.25 0.50"] {
    set title sprintf("roughness %s", r)
    plot sprintf("%s/tail-%s.dat", data, r) using 1:2 with lines lw 3 lc rgb "#222222" title "GGX", \
         "" using 1:3 with lines lw 2 dt 2 lc rgb "#d95f02" title "1 lobe", \
         "" using 1:4 with lines lw 2 lc rgb "#1b9e77" title "2 lobes"
}
unset multiplot
