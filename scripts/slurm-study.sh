#!/usr/bin/env bash
# Runs a slosh study on a Slurm cluster: a job array of N elements, element K running share K of the heavy
# tasks (`slosh study --shard K/N`, cost-balanced by the built-in work estimate; `slosh study --plan N`
# prints the shares), and a merge job, started when every element has succeeded, that reuses their results
# and writes the tables, plots and report. OUT must be a folder every node sees (a cluster file system).
#
#   scripts/slurm-study.sh -n 16 -c 32 -t 12:00:00 -o /scratch/$USER/paper-out -- --preset paper
#
# The job scripts are written to OUT/slurm/ (shard.sbatch, merge.sbatch) and their logs go there too. A
# failed element can be resubmitted alone (sbatch --array=K OUT/slurm/shard.sbatch), then the merge
# (sbatch OUT/slurm/merge.sbatch); a rerun resumes each case from its checkpoint.
set -euo pipefail

usage() {
  cat <<'EOF'
usage: slurm-study.sh -o OUT [options] [-- slosh study arguments...]
  -o OUT         output folder on a file system every node sees (required)
  -n N           array elements (shards), default 16
  -c CPUS        CPUs per element (--cpus-per-task and slosh --threads), default 16
  -t TIME        time limit per element and for the merge, default 24:00:00
  -p PARTITION   partition
  -A ACCOUNT     account
  -s SLOSH       the slosh executable (default: build/app/slosh beside this script's folder, else PATH)
  -x ARG         one more sbatch argument for both jobs (repeatable), e.g. -x --mem=64G
  -m ok|any      start the merge after every element succeeded (ok, default) or after all ended (any:
                 the merge then runs whatever failed itself)
  -d             dry run: write the job scripts and print the sbatch commands, submit nothing
EOF
}

out="" n=16 cpus=16 time="24:00:00" partition="" account="" slosh="" merge_after="ok" dry=0
extra=()
while getopts "o:n:c:t:p:A:s:x:m:dh" opt; do
  case "$opt" in
    o) out="$OPTARG" ;;
    n) n="$OPTARG" ;;
    c) cpus="$OPTARG" ;;
    t) time="$OPTARG" ;;
    p) partition="$OPTARG" ;;
    A) account="$OPTARG" ;;
    s) slosh="$OPTARG" ;;
    x) extra+=("$OPTARG") ;;
    m) merge_after="$OPTARG" ;;
    d) dry=1 ;;
    h) usage; exit 0 ;;
    *) usage >&2; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
[ "${1:-}" = "--" ] && shift
study_args=("$@")

die() { echo "slurm-study: error: $*" >&2; exit 2; }
[ -n "$out" ] || { usage >&2; die "-o OUT is required"; }
[[ "$n" =~ ^[1-9][0-9]*$ ]] || die "-n '$n': expected a positive whole number"
[[ "$cpus" =~ ^[1-9][0-9]*$ ]] || die "-c '$cpus': expected a positive whole number"
[[ "$merge_after" = ok || "$merge_after" = any ]] || die "-m '$merge_after': expected ok or any"
for a in "${study_args[@]}"; do
  case "$a" in --out | -o | --out=* | --shard | --shard=* | --threads | -j | --threads=* | --plan | --plan=*)
    die "'$a' is set by this script (-o, -n, -c); give the other slosh study arguments after --" ;;
  esac
done
if [ -z "$slosh" ]; then
  here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
  if [ -x "$here/build/app/slosh" ]; then slosh="$here/build/app/slosh"; else slosh="$(command -v slosh || true)"; fi
fi
[ -n "$slosh" ] && [ -x "$slosh" ] || die "no slosh executable (build it, or give -s SLOSH)"
slosh="$(cd "$(dirname "$slosh")" && pwd)/$(basename "$slosh")"
mkdir -p "$out/slurm"
out="$(cd "$out" && pwd)"

# The plan, here and now: checks the study (a bad argument fails before anything is queued) and shows the
# shares each element will run.
"$slosh" study "${study_args[@]}" --threads "$cpus" --plan "$n" | tee "$out/slurm/plan.txt"

q() { printf '%q ' "$@"; }
header() {  # name, log
  echo "#!/usr/bin/env bash"
  echo "#SBATCH --job-name=$1"
  echo "#SBATCH --cpus-per-task=$cpus"
  echo "#SBATCH --ntasks=1"
  echo "#SBATCH --time=$time"
  echo "#SBATCH --output=$out/slurm/$2"
  [ -n "$partition" ] && echo "#SBATCH --partition=$partition"
  [ -n "$account" ] && echo "#SBATCH --account=$account"
  echo "set -euo pipefail"
}
{
  header slosh-shard "shard-%a.log"
  echo ": \"\${SLURM_ARRAY_TASK_ID:?submit with sbatch --array=0-$((n - 1))}\""
  echo "exec $(q "$slosh" study "${study_args[@]}") --threads $cpus --shard \"\$SLURM_ARRAY_TASK_ID/$n\" --out $(q "$out")"
} > "$out/slurm/shard.sbatch"
{
  header slosh-merge "merge.log"
  echo "exec $(q "$slosh" study "${study_args[@]}") --threads $cpus --out $(q "$out")"
} > "$out/slurm/merge.sbatch"

array_cmd=(sbatch --parsable "--array=0-$((n - 1))" "${extra[@]}" "$out/slurm/shard.sbatch")
if [ "$dry" = 1 ]; then
  echo "slurm-study: dry run; would submit:"
  echo "  $(q "${array_cmd[@]}")"
  extras=""
  [ ${#extra[@]} -gt 0 ] && extras="$(q "${extra[@]}")"
  echo "  sbatch --parsable --dependency=after${merge_after}:<array job id> ${extras}$(q "$out/slurm/merge.sbatch")"
  exit 0
fi
command -v sbatch > /dev/null || die "sbatch not found (not on a Slurm login node?); -d writes the scripts only"
array_id="$("${array_cmd[@]}")"
array_id="${array_id%%;*}"  # "id;cluster" on multi-cluster sites
merge_id="$(sbatch --parsable "--dependency=after${merge_after}:${array_id}" "${extra[@]}" "$out/slurm/merge.sbatch")"
merge_id="${merge_id%%;*}"
cat <<EOF
slurm-study: submitted the array job $array_id (elements 0-$((n - 1)), logs $out/slurm/shard-K.log) and the merge
job $merge_id (after$merge_after; log $out/slurm/merge.log). Watch: squeue -u \$USER. Each element records
its cases in $out/manifest-shard-K-of-$n.json; the merge writes $out/report.html.
If an element fails, the merge never starts: resubmit it with
  sbatch --array=K $out/slurm/shard.sbatch
then the merge with
  sbatch $out/slurm/merge.sbatch
EOF
