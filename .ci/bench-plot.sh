#!/usr/bin/env bash
# Plots `shadelab-bench grid --csv CSV` as a PNG: time per frame against RMSE (both log scale), one
# panel per scene (lighting model x light count: errors of different scenes are not comparable), one
# colour per shading model and one point shape per specular approximation; each panel's Pareto front
# (no configuration of that scene is both at least as fast and as accurate) is joined and labelled.
#
#   .ci/bench-plot.sh CSV PNG
#
# Needs gnuplot (Debian 12: gnuplot-nox). docs/performance.md shows the result.
set -euo pipefail

if (($# != 2)); then
    echo "usage: $0 GRID.csv PLOT.png   (GRID.csv from: shadelab-bench grid --csv GRID.csv)" >&2
    exit 2
fi
csv=$1
png=$2
if ! command -v gnuplot >/dev/null; then
    echo "bench-plot: gnuplot is not installed (Debian: apt-get install gnuplot-nox)" >&2
    exit 2
fi
if [[ ! -r $csv ]]; then
    echo "bench-plot: cannot read $csv" >&2
    exit 2
fi
header=$(head -n 1 "$csv")
expected="shading,detail,model,lights,program,culling,specular,ms_per_frame,ms_p25,ms_p75,first_frame_ms,frames,max_abs,rmse,psnr_db,p999_abs,differ_8bit,coverage_mismatch,covered,lights_drawn,pareto,name,variant"
if [[ $header != "$expected" ]]; then
    echo "bench-plot: $csv does not have the columns of shadelab-bench grid --csv:" >&2
    echo "  expected: $expected" >&2
    echo "  got:      $header" >&2
    exit 2
fi

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
count=$(($(wc -l <"$csv") - 1))
panels=()
# One data file per scene: "ms rmse shading specular"; and its front sorted by time with a short
# quoted label (the name without the model and light count, which the panel title gives).
for model in phong blinn-phong; do
    for lights in 1 4 16; do
        scene="${model}_${lights}"
        awk -F, -v m="$model" -v l="$lights" 'NR > 1 && $3 == m && $4 == l { print $8, $14, $1, $7 }' "$csv" \
            >"$work/$scene.dat"
        [[ -s $work/$scene.dat ]] || continue
        awk -F, -v m="$model" -v l="$lights" 'NR > 1 && $3 == m && $4 == l && $21 == 1 {
                print $8, $14, "\"" $1 " " $2 "x" 2 * $2 " " $5 " " ($6 == "on" ? "cull" : "nocull") " " $7 "\"" }' "$csv" |
            sort -g -k1,1 >"$work/${scene}_front.dat"
        panels+=("$scene")
    done
done
if ((${#panels[@]} == 0)); then
    echo "bench-plot: $csv holds no configurations" >&2
    exit 2
fi
columns=$(( ${#panels[@]} < 3 ? ${#panels[@]} : 3 ))
rows=$(( (${#panels[@]} + columns - 1) / columns ))

{
    echo "set terminal pngcairo size $((620 * columns + 260)),$((520 * rows + 60)) noenhanced font 'DejaVu Sans,10'"
    echo "set output '$png'"
    echo "set multiplot layout $rows,$columns title 'shadelab-bench: time per frame against RMSE, $count configurations ($(basename "$csv")); Pareto fronts in pink' font ',12'"
    echo "set logscale xy"
    echo "set format y '%.0e'"
    echo "set grid xtics ytics mxtics mytics lc rgb '#dddddd'"
    echo "set xlabel 'median ms per frame (llvmpipe, to glFinish)'"
    echo "set ylabel 'RMSE vs analytic truth'"
    first=1
    for scene in "${panels[@]}"; do
        model=${scene%_*}
        lights=${scene##*_}
        echo "set title '$model, $lights light$([[ $lights == 1 ]] || echo s) ($(( lights == 1 ? 1 : lights / 2 )) within reach)'"
        if ((first)); then echo "set key top right font ',8' box opaque"; else echo "unset key"; fi
        first=0
        d="$work/$scene.dat"
        f="$work/${scene}_front.dat"
        plot="plot"
        sep=""
        for shading in flat gouraud phong; do
            case $shading in flat) colour="#d95f02" ;; gouraud) colour="#1b9e77" ;; phong) colour="#7570b3" ;; esac
            for approx in pow schlick spherical-gaussian; do
                case $approx in pow) pt=7 ;; schlick) pt=5 ;; spherical-gaussian) pt=9 ;; esac
                plot+="$sep '$d' using (strcol(3) eq '$shading' && strcol(4) eq '$approx' ? \$1 : NaN):2 with points pt $pt ps 1.0 lc rgb '$colour' title '$shading, $approx'"
                sep=", "
            done
        done
        if [[ -s $f ]]; then
            plot+=", '$f' using 1:2 with steps lw 2 lc rgb '#e7298a' title 'Pareto front'"
            plot+=", '' using 1:2 with points pt 6 ps 2.0 lw 2 lc rgb '#e7298a' notitle"
            plot+=", '' using 1:2:3 with labels left offset 1.0,0.5 font ',7' tc rgb '#444444' notitle"
        fi
        echo "$plot"
    done
    echo "unset multiplot"
} >"$work/plot.gp"
gnuplot "$work/plot.gp"
echo "bench-plot: wrote $png ($count configurations, ${#panels[@]} scenes)"
