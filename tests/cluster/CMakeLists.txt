# Sweeps on a Slurm cluster (docs/design.md, "Running on a cluster"): the job array script
# (label core), acrl-cli sweep slurm with a stand-in sbatch (label cli), and a real sweep
# through the one-node cluster of start_local_slurm.sh (label cluster: needs root and Debian's
# slurm-wlm and munge; with CI set it fails rather than skips without them).
acrl_add_test(test_slurm_script SOURCES test_slurm_script.cc LIBS acrl_sweep acrl_io LABELS core)
if(NOT ACRL_CORE_ONLY)
  acrl_add_test(test_cli_sweep_slurm SOURCES test_cli_sweep_slurm.cc LIBS acrl_io LABELS cli)
  add_dependencies(test_cli_sweep_slurm acrl-cli)
  acrl_add_test(test_sweep_slurm_cluster SOURCES test_sweep_slurm_cluster.cc LIBS acrl_io
                LABELS cluster)
  add_dependencies(test_sweep_slurm_cluster acrl-cli)
endif()
