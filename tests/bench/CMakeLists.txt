# SPDX-License-Identifier: GPL-3.0-or-later
add_executable(fragsim_bench bench_step.cpp)
target_link_libraries(fragsim_bench PRIVATE fragsim_app fragsim_sim fragsim_crosscheck)
# How much --vtk-every slows a run (prints medians and ratios; not a test).
add_executable(fragsim_bench_vtk bench_vtk.cpp)
target_link_libraries(fragsim_bench_vtk PRIVATE fragsim_app)
# Not a timing: the benchmark refuses a --baseline that is empty (a failed $(baseline.sh REV))
# or not an executable file, naming it, with exit 2, before anything runs.
add_test(NAME bench.baseline_refused
  COMMAND sh -c "for b in '' /nonexistent/fragsim_bench; do \
    out=$($<TARGET_FILE:fragsim_bench> --baseline \"$b\" 2>&1); rc=$?; \
    [ $rc -eq 2 ] || { echo \"--baseline '$b': exit $rc, expected 2\"; exit 1; }; \
    case \"$out\" in *\"--baseline '$b': not an executable file\"*) ;; *) echo \"--baseline '$b': $out\"; exit 1;; esac; \
  done")
