# Parameter sweeps (docs/design.md, "Parameter sweeps"): a plan of grid points x conditions x
# seeds, its tasks run and resumed through one small result file each, and their collection.
add_library(acrl_sweep STATIC sweep_grid.cc sweep_plan.cc sweep_task_result.cc sweep_claim.cc
            claim_refresher.cc sweep_runner.cc sweep_status.cc sweep_collect.cc power_sweep.cc)
target_link_libraries(acrl_sweep PUBLIC acrl_options acrl_batch acrl_study acrl_stats acrl_io
                      acrl_power Threads::Threads)
target_sources(acrl_sweep PRIVATE slurm_script.cc)  # the job array of `sweep slurm`
