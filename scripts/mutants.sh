#!/usr/bin/env bash
# Deliberate bugs (mutants) that the test suite must catch (docs/reliability.md, "Mutants").
#
# Each mutant changes one source file, or the environment of one test, in a scratch git worktree
# of HEAD with a build directory of its own; this tree is never touched. The scratch copy is reset
# before every mutant. The script first runs every test it will use on the unmutated copy (they
# must pass), then, per mutant, applies it, rebuilds only the targets of its tests and runs them:
# every listed test must fail. A listed test that passes lets the mutant survive.
#
# Usage: scripts/mutants.sh [--list] [--remove] [--rev REV] [NAME...]   (no NAME: every mutant)
#   --list     print the mutants and exit
#   --remove   delete the scratch worktree and exit
#   --rev REV  mutate commit REV instead of HEAD (e.g. an older main, to see what its tests
#              missed; use another ARBIB_MUTANTS_DIR to keep both builds)
# Environment: ARBIB_MUTANTS_DIR (scratch worktree; default build/mutants), JOBS (default 2).
# Exit status: 0 every mutant killed, 1 a mutant survived, 2 the script could not run one (a
# mutant that no longer applies, a build failure, or a test failing on the unmutated code).
# Builds run under `nice -n 10`. It tests a commit (HEAD by default), not uncommitted changes.
set -euo pipefail

repo=$(cd "$(dirname "$0")/.." && pwd)
scratch=${ARBIB_MUTANTS_DIR:-$repo/build/mutants}
build=$scratch/build/release
jobs=${JOBS:-2}

# --- the mutants -------------------------------------------------------------------------------
# mutant NAME FILE OLD NEW TESTS [WRAPPER]
#   FILE/OLD/NEW: OLD must occur exactly once in FILE and is replaced by NEW (FILE "-": no source
#   change, the mutant is WRAPPER alone). TESTS: space-separated test executables, each optionally
#   followed by ":FUNCTION" to run one test function. WRAPPER: a command prefix for the tests.
names=()
declare -A file old new tests wrapper what
mutant() {
    names+=("$1")
    file[$1]=$2 old[$1]=$3 new[$1]=$4 tests[$1]=$5 wrapper[$1]=${6:-}
}

mutant resume-ignores-checkpoint core/evolution/EvolutionJob.cpp \
    'if (options.resume && QFileInfo::exists(checkpointPath)) {' \
    'if (false && options.resume && QFileInfo::exists(checkpointPath)) {' \
    'tst_evolutionrun tst_crashsafety tst_reproduction tst_evolutionworker'
what[resume-ignores-checkpoint]='--resume restarts every run instead of continuing its checkpoint'

mutant xoshiro-rotation core/util/Rng.h \
    's_[3] = rotl(s_[3], 45);' 's_[3] = rotl(s_[3], 44);' 'tst_rng'
what[xoshiro-rotation]='a rotation constant of xoshiro256** changed (45 -> 44)'

mutant sse2-drops-input core/network/CompiledNetwork.cpp \
    'const __m128d next = _mm_add_pd(_mm_add_pd(vi, decayed), _mm_loadu_pd(pending + i));' \
    'const __m128d next = _mm_add_pd(vi, decayed);' 'tst_compilednetwork'
what[sse2-drops-input]='the SSE2 neuron update drops every synaptic input'

mutant scalar-drops-input core/network/CompiledNetwork.cpp \
    'const double next = p.vInf[i] + (p.v[i] - p.vInf[i]) * p.decay[i] + p.pending[i];' \
    'const double next = p.vInf[i] + (p.v[i] - p.vInf[i]) * p.decay[i];' 'tst_compilednetwork'
what[scalar-drops-input]='the scalar neuron update drops every synaptic input'

mutant python3-missing-under-ci - '' '' 'tst_brian2check' 'env CI=true ARBIB_PYTHON=/nonexistent/python3'
what[python3-missing-under-ci]='CI=true and no python3: the Brian2 check must fail, not skip'

mutant brian2-missing-under-ci - '' '' 'tst_brian2check' 'env CI=true ARBIB_PYTHON=@SCRATCH@/build/python3-without-brian2'
what[brian2-missing-under-ci]='CI=true and a python3 without Brian2: the Brian2 check must fail, not skip'

mutant tmpfs-missing-under-ci - '' '' \
    'tst_crashsafety:fullDiskIsReportedAndLosesNothing tst_crashsafety:fullDiskDuringEvolutionLosesNoGeneration' \
    'setpriv --reuid=65534 --regid=65534 --clear-groups env CI=true HOME=/tmp'
what[tmpfs-missing-under-ci]='CI=true as a user who cannot mount: the full-disk tests must fail, not skip'

mutant michel-wrong-reason core/world/MichelWorld.cpp \
    'if (!(x > 0.0 && x < 1000.0 && y > 0.0 && y < 1000.0)) {' \
    'if (false) {' 'tst_badinput'
what[michel-wrong-reason]='a Michel object outside the world is rejected later, for another reason'

mutant ir-noise-off-kheperaII core/robot/KheperaIIIrSensor.cpp \
    'value = std::min(value * rng.uniform(0.90, 1.10), kIrMax);' \
    'value = std::min(value + 0.0 * rng.uniform(0.90, 1.10), kIrMax);' 'tst_irsensor'
what[ir-noise-off-kheperaII]='the Khepera II IR noise factor is drawn but not applied'

mutant ir-noise-narrow-michel core/robot/MichelIrSensor.cpp \
    'value *= rng.uniform(0.90, 1.10);' 'value *= rng.uniform(0.95, 1.05);' 'tst_irsensor'
what[ir-noise-narrow-michel]='the Michel IR noise is +-5 % instead of the documented +-10 %'

mutant ksim-never-front core/robot/KSimContact.cpp \
    'if (std::abs(along) >= std::cos(params.ksimFrontHalfAngle)) {' \
    'if (std::abs(along) > 1.5) {' 'tst_contactmodel'
what[ksim-never-front]='KSim contacts: every hit is treated as a side hit (a head-on robot creeps back and forth)'

mutant friction-ignored core/robot/FrictionContact.cpp \
    'std::max(0.0, slide - frictionCoefficient * stopped) / slide' \
    'std::max(0.0, slide - 0.0 * frictionCoefficient * stopped) / slide' 'tst_contactmodel tst_fastpath'
what[friction-ignored]='friction contacts slide freely (the coefficient is not applied)'

mutant contact-term-dropped core/evolution/Fitness.cpp \
    'sum += contactCoefficient * static_cast<double>(contactSteps);' \
    'sum += 0.0 * static_cast<double>(contactSteps);' 'tst_fitness'
what[contact-term-dropped]='the fitness ignores the steps in contact (k_c)'

mutant protocol-value-off-by-one core/khepera/Protocol.cpp \
    'r.values[static_cast<std::size_t>(i)] = static_cast<std::int32_t>(v);' \
    'r.values[static_cast<std::size_t>(i)] = static_cast<std::int32_t>(v - (n < kMaxValues && i == n - 1 ? 1 : 0));' \
    'tst_protocol'
what[protocol-value-off-by-one]='the last value of a reply shorter than eight values is one too low'

mutant figure-rows-collapsed widgets/figures/Figures.cpp \
    'const double y = static_cast<double>(motors.size() - 1 - row);' \
    'const double y = static_cast<double>((motors.size() - 1 - row) / 2);' 'tst_figures'
what[figure-rows-collapsed]='the spike figure draws two motor neurons per row'

mutant default-coefficient-changed core/evolution/EvolutionConfig.cpp \
    'k[1] = -0.001;  // left diagonal' 'k[1] = -0.0005;  // left diagonal' 'tst_evolutionconfig'
what[default-coefficient-changed]='a default fitness coefficient changed without the docs'

mutant pairing-window-strict core/network/Plasticity.h \
    'step - s.lastPreStep <= c.windowSteps;' 'step - s.lastPreStep < c.windowSteps;' \
    'tst_brian2check'
what[pairing-window-strict]='a facilitatory event exactly W steps after the CS spike is no longer paired'

mutant compiled-forgets-cs-spike core/network/CompiledNetwork.cpp \
    'plLastPre_[p] = st.lastPreStep;' 'plShort_[p] += 0.0 * static_cast<double>(st.lastPreStep);' \
    'tst_plasticity tst_learningprotocols'
what[compiled-forgets-cs-spike]='the fast path never records the CS spike, so nothing is ever paired'

mutant habituation-not-applied core/network/Plasticity.h \
    's.shortMv = c.minMv + (s.shortMv - c.minMv) * c.keep;' 's.shortMv = s.shortMv + 0.0 * c.keep;' \
    'tst_learningprotocols'
what[habituation-not-applied]='a transmitted spike no longer depresses its plastic synapse'

mutant lamarckian-writes-nothing core/evolution/EvolutionRun.cpp \
    'pop = std::move(learned);' 'learned.clear();' 'tst_learningevolution'
what[lamarckian-writes-nothing]='Lamarckian evaluation discards the learned efficacies'

mutant redundancy-penalty-ignored core/evolution/EvolutionRun.cpp \
    'if (config_.redundancyPenalty != 0.0) {' 'if (false) {' \
    'tst_evolutionrun:redundancyPenaltyRemovesRedundantNeurons'
what[redundancy-penalty-ignored]='selection ignores redundancy_penalty (the wall preset loses its parsimony)'

mutant size-penalty-ignored core/evolution/EvolutionRun.cpp \
    'if (config_.sizePenalty != 0.0)' 'if (false)' \
    'tst_evolutionrun:sizePenaltyShrinksTheGenomes'
what[size-penalty-ignored]='selection ignores size_penalty'

mutant stale-temporaries-kept core/util/AtomicFile.cpp \
    'if (!suffix.match(entry).hasMatch())' 'if (true)' \
    'tst_crashsafety:resumeRemovesTemporariesOfAKilledWrite'
what[stale-temporaries-kept]='--resume leaves the temporaries of a killed atomic write behind'

mutant stale-temporaries-greedy core/util/AtomicFile.cpp \
    'if (!suffix.match(entry).hasMatch())' 'if (false)' \
    'tst_crashsafety:resumeRemovesTemporariesOfAKilledWrite'
what[stale-temporaries-greedy]='--resume also removes look-alikes of files the job does not write'

mutant facilitation-uncapped core/evolution/GenomeOperators.cpp \
    'hi = std::min(hi, std::max(facilitationMaxMv, 1e-3));' '(void)facilitationMaxMv;' \
    'tst_learningevolution:operatorsKeepNetworksValid'
what[facilitation-uncapped]='weight perturbation pushes a facilitation past facilitation_max_mv'

mutant orphans-kept core/evolution/GenomeOperators.cpp \
    'if (!connected)' 'if (!connected && false)' \
    'tst_genomeoperators:deletionRemovesTheNeuronsItLeavesUnconnected'
what[orphans-kept]='remove_orphans removes nothing'

# --- machinery ---------------------------------------------------------------------------------
say() { printf '%s\n' "$*" >&2; }

replace_once() {  # FILE OLD NEW
    python3 - "$1" "$2" "$3" <<'PY'
import sys
path, old, new = sys.argv[1:]
text = open(path, encoding="utf-8").read()
count = text.count(old)
if count != 1:
    sys.exit(f"{path}: the mutant's original text occurs {count} times, expected once; "
             "update scripts/mutants.sh")
open(path, "w", encoding="utf-8").write(text.replace(old, new))
PY
}

test_binary() {  # NAME
    find "$build/tests" -type f -name "$1" -perm -u+x -print -quit
}

run_test() {  # SPEC WRAPPER LOG: 0 when the test passed
    local spec=$1 wrap=$2 log=$3 name=${1%%:*} fn=
    [[ $spec == *:* ]] && fn=${spec#*:}
    local bin
    bin=$(test_binary "$name")
    [[ -n $bin ]] || { say "no test executable $name in $build"; return 2; }
    wrap=${wrap//@SCRATCH@/$scratch}
    # shellcheck disable=SC2086 # WRAPPER is a command prefix
    (cd "$build" && $wrap env QT_QPA_PLATFORM=offscreen timeout 900 "$bin" $fn) >"$log" 2>&1
}

build_targets() {  # TARGET...
    nice -n 10 cmake --build "$build" -j "$jobs" --target "$@" >"$scratch/build/mutants-build.log" 2>&1 || {
        tail -30 "$scratch/build/mutants-build.log" >&2
        return 1
    }
}

targets_of() {  # SPECS: the executables, without function names, once each
    local t out=()
    for t in $1; do out+=("${t%%:*}"); done
    printf '%s\n' "${out[@]}" | sort -u
}

prepare_scratch() {
    local head
    head=$(git -C "$repo" rev-parse --verify "$rev^{commit}")
    if [[ $rev == HEAD && -n $(git -C "$repo" status --porcelain --untracked-files=no) ]]; then
        say "note: uncommitted changes are not tested; mutants apply to HEAD $(git -C "$repo" rev-parse --short HEAD)"
    fi
    if [[ ! -e $scratch/.git ]]; then
        mkdir -p "$(dirname "$scratch")"
        git -C "$repo" worktree add --detach "$scratch" "$head" >/dev/null
    fi
    git -C "$scratch" reset -q --hard
    git -C "$scratch" checkout -q --detach "$head"
    mkdir -p "$scratch/build"
    [[ -f $build/CMakeCache.txt ]] ||
        (cd "$scratch" && cmake --preset release >"$scratch/build/mutants-configure.log")
    # A python3 that cannot import Brian2: Debian's, without its site (dist-packages) directories.
    printf '#!/bin/sh\nexec /usr/bin/python3 -S "$@"\n' >"$scratch/build/python3-without-brian2"
    chmod +x "$scratch/build/python3-without-brian2"
}

rev=HEAD
while [[ $# -gt 0 ]]; do
    case $1 in
        --list)
            for n in "${names[@]}"; do printf '%-28s %s (%s)\n' "$n" "${what[$n]}" "${tests[$n]}"; done
            exit 0 ;;
        --remove)
            git -C "$repo" worktree remove --force "$scratch"
            exit 0 ;;
        --rev)
            rev=${2:?--rev needs a commit}
            shift 2 ;;
        -*)
            say "unknown option $1"
            exit 2 ;;
        *)
            break ;;
    esac
done
selected=("$@")
[[ ${#selected[@]} -gt 0 ]] || selected=("${names[@]}")
for n in "${selected[@]}"; do
    [[ -n ${tests[$n]:-} ]] || { say "unknown mutant $n (see --list)"; exit 2; }
done
if [[ $(id -u) -ne 0 ]]; then
    for i in "${!selected[@]}"; do
        if [[ ${selected[$i]} == tmpfs-missing-under-ci ]]; then
            say "skipping tmpfs-missing-under-ci: it drops root privileges, so it needs root"
            unset 'selected[i]'
        fi
    done
fi

prepare_scratch
trap 'git -C "$scratch" checkout -q -- . 2>/dev/null || true' EXIT  # leave the copy unmutated
logs=$scratch/build/mutant-logs
rm -rf "$logs" && mkdir -p "$logs"

# Every test used must pass on the unmutated code, or a failure would prove nothing.
specs=()
for n in "${selected[@]}"; do
    for t in ${tests[$n]}; do specs+=("$t"); done
done
mapfile -t all_targets < <(targets_of "${specs[*]}")
say "building ${all_targets[*]} (unmutated) in $build"
build_targets "${all_targets[@]}" || { say "the unmutated build failed"; exit 2; }
for spec in $(printf '%s\n' "${specs[@]}" | sort -u); do
    if ! run_test "$spec" "" "$logs/baseline-${spec//:/-}.log"; then
        say "baseline: $spec fails without any mutant (log: $logs/baseline-${spec//:/-}.log)"
        exit 2
    fi
done
say "baseline: every test passes unmutated"

survivors=()
for n in "${selected[@]}"; do
    git -C "$scratch" checkout -q -- .
    if [[ ${file[$n]} != - ]]; then
        replace_once "$scratch/${file[$n]}" "${old[$n]}" "${new[$n]}" || exit 2
    fi
    mapfile -t targets < <(targets_of "${tests[$n]}")
    if ! build_targets "${targets[@]}"; then
        say "$n: the mutant does not build"
        git -C "$scratch" checkout -q -- .
        exit 2
    fi
    caught=() missed=()
    for spec in ${tests[$n]}; do
        log=$logs/$n-${spec//:/-}.log
        if run_test "$spec" "${wrapper[$n]}" "$log"; then missed+=("$spec"); else caught+=("$spec"); fi
    done
    git -C "$scratch" checkout -q -- .
    if [[ ${#missed[@]} -eq 0 ]]; then
        printf 'killed    %-28s by %s\n' "$n" "${caught[*]}"
    else
        printf 'SURVIVED  %-28s %s passed (logs in %s)\n' "$n" "${missed[*]}" "$logs"
        survivors+=("$n")
    fi
done
# Leave the scratch build matching the commit, for the next run.
build_targets "${all_targets[@]}" || true

if [[ ${#survivors[@]} -gt 0 ]]; then
    say "${#survivors[@]} of ${#selected[@]} mutants survived: ${survivors[*]}"
    exit 1
fi
say "all ${#selected[@]} mutants killed"
