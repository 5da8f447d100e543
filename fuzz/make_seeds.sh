#!/usr/bin/env bash
# Writes the fuzz seed corpora: small valid inputs of every format the parsers read, made here from the
# formats' layouts (docs/reliability.md), plus, where the shared records folder exists, the headers and
# first samples of the real records (never committed: copied into the build folder only).
# Usage: make_seeds.sh OUT_DIR SOURCE_DIR [SHARED_DIR]
set -euo pipefail
out=$1
src=$2
shared=${3:-}
rm -rf "$out"
for t in record_at2 record_smc record_esm record_text tank excitation periods study; do mkdir -p "$out/$t"; done

# --- PEER AT2: the three header styles, the El Centro 4-line style, a Fortran D exponent, CRLF.
body='  1.0E-01 -2.0E-01  3.0E-01  4.0E-01  5.0E-01\n -6.0E-01  7.0E-01\n'
head='PEER NGA STRONG MOTION DATABASE RECORD\nTest, 1/1/2000, STA, 0\nACCELERATION TIME SERIES IN UNITS OF G\n'
printf "${head}NPTS=      7, DT=   0.005 SEC\n${body}" > "$out/record_at2/new.AT2"
printf "${head}NPTS=  7, DT= .00500 SEC\n${body}" > "$out/record_at2/old.AT2"
printf "${head}7 0.00500 NPTS, DT\n${body}" > "$out/record_at2/nga1.AT2"
printf "${head}NPTS=  7, DT= .5000D-02 SEC\n${body}" > "$out/record_at2/fortran_d.AT2"
printf "${head}NPTS=      7, DT=   0.005 SEC\n${body}" | sed 's/$/\r/' > "$out/record_at2/crlf.AT2"
printf 'Data for El Centro\n9 points at 0.02 sec\nThe units are (g)\nNPTS=  9, DT= .02000 SEC\n   0.00630   0.00364   0.00099   0.00428   0.00758   0.01087   0.00682   0.00277\n  -0.00128\n' \
  > "$out/record_at2/elcentro.AT2"

# --- USGS SMC: 11 text lines, 6 x 8 integers (#16 comment lines, #17 samples), 10 x 5 reals (#2 samples/s),
# comments, then values that touch.
smc() {
  printf '0 UNKNOWN\n'
  for _ in $(seq 10); do printf '*\n'; done
  for l in 0 1 2 3 4 5; do
    for k in 0 1 2 3 4 5 6 7; do
      i=$((8 * l + k))
      if [ $i -eq 15 ]; then v=2; elif [ $i -eq 16 ]; then v=$1; else v=-32768; fi
      printf '%10d' $v
    done
    printf '\n'
  done
  for l in $(seq 0 9); do
    for k in 0 1 2 3 4; do if [ $((5 * l + k)) -eq 1 ]; then printf '  0.5000000E+02'; else printf '  0.1700000E+39'; fi; done
    printf '\n'
  done
  printf '|comment\n| Data values scaled by the factor  0.981E+03\n'
  printf ' 9.5746585E-04 4.5568822E-03 2.7620741E-03 7.4581211E-03 5.5136122E-03\n 1.1365572E-02-5.7981615E-03\n'
}
smc 7 > "$out/record_smc/a.smc"

# --- ESM / ISESD ASCII.
printf 'EVENT_NAME: TEST\nEVENT_ID: X\nSTATION_CODE: STA\nSTREAM: HNE\nNDATA: 4\nSAMPLING_INTERVAL_S: 0.010\nUNITS: cm/s^2\nUSER1:\n1.5\n-2.5\n3.0\n0.25\n' \
  > "$out/record_esm/a.txt"

# --- Text columns: CSV with a column header, slosh's own motion file, bare columns, one column.
printf 'time,acc (g)\n0,0\n0.02,0.1\n0.04,-0.2\n0.06,0.05\n' > "$out/record_text/a.csv"
printf '# slosh motion\n# units: m/s2\n# dt: 0.01\n# synthetic: true\ntime_s,accel_m_s2\n0,0\n0.01,1.25\n0.02,-2.5\n0.03,0.125\n' \
  > "$out/record_text/motion.csv"
printf '0.0 1.0\n0.02 2.0\n0.04 3.0\n' > "$out/record_text/bare.dat"
printf '# dt: 0.01\n# units: g\n0.1\n0.2\n-0.3\n' > "$out/record_text/one.txt"

# --- The real records' headers and first samples, with NPTS set to the samples kept.
if [ -n "$shared" ] && [ -d "$shared/records" ]; then
  for f in "$shared"/records/*; do
    [ -f "$f" ] || continue
    name=$(basename "$f")
    case "$name" in
      *.AT2)
        head -n 4 "$f" > "$out/record_at2/real_$name.head"
        sed -n '5,14p' "$f" > "$out/record_at2/real_$name.body"
        n=$(awk '{ n += NF } END { print n }' "$out/record_at2/real_$name.body")
        { sed -n '1,3p' "$out/record_at2/real_$name.head"
          sed -n '4p' "$out/record_at2/real_$name.head" | sed -E "s/(NPTS *= *)[0-9]+/\1$n/; s/^( *)[0-9]+( +[-+0-9.eEdD]+ +NPTS)/\1$n\2/"
          cat "$out/record_at2/real_$name.body"; } > "$out/record_at2/real_$name"
        rm -f "$out/record_at2/real_$name.head" "$out/record_at2/real_$name.body" ;;
      *.dat|*.csv|*.txt)
        head -n 40 "$f" > "$out/record_text/real_$name" ;;
    esac
  done
fi

# --- Tank specs.
i=0
for s in 'box:L=3,B=3,H=3' 'cylinder:R=1.744,H=3' 'cyl:D=3.488,H=3' 'rect:L=0.6,B=0.12,H=0.3' 'circular:R=0.5,H=0.6'; do
  printf '%s' "$s" > "$out/tank/$i"; i=$((i + 1))
done

# --- Excitations and accelerations with units.
i=0
for s in 'none' 'harmonic:a0=0.02g,f=0.4' 'harmonic:a0=0.3m/s2,f=1.5' 'harmonic:a0=30gal,f=0.25' '0.6g' '5.886' '300gal' '2.5 m/s2' 'cm/s^2'; do
  printf '%s' "$s" > "$out/excitation/$i"; i=$((i + 1))
done

# --- Period lists (and their @FILE contents) and damping lists.
i=0
for s in '0.1,0.5,2' '0.01:20:100' '0.02:10:150' '0.05:5:40' '0.005,0.05' '0.2\n0.4 # comment\n0.8, 1.6\n'; do
  printf "$s" > "$out/periods/$i"; i=$((i + 1))
done

# --- Study files: the bundled study, a minimal one with a preset table, --set lines.
cp "$src/data/studies/paper.toml" "$out/study/paper.toml"
cat > "$out/study/minimal.toml" <<'TOML'
[study]
name = "t"
[[tank]]
name = "rect"
spec = "box:L=3,B=3,H=3"
[fills]
cases = [2.0]
periods = [1.0, 2.0]
[[motion]]
name = "kobe"
file = "kobe.AT2"
fallback = { synth = { magnitude = 6.9, distance_km = 10, seed = 7 } }
[processing]
spectrum_periods = "0.02:10:150"
[solver]
dx = 0.2
window = 1.5
[presets.tiny]
notes = "a test preset"
[presets.tiny.solver]
dx = 0.4
TOML
printf 'solver.dx=0.1\nfills.cases=[1.0, 2.5]\nmotion.m.synth.seed=9\ntank.rect.spec=box:L=2,B=1,H=3\nprocessing.scale_pga=0.3g\n' \
  > "$out/study/overrides"
echo "make_seeds: wrote $(find "$out" -type f | wc -l) seeds under $out"
