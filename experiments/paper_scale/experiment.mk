# Experiment "paper_scale": the paper-profile experts, generalist and MTAC controller, their sweep
# (configs/sweeps/paper_scale.yaml, 30 trials per row cell, the banded test map) and one report
# (experiments/paper_scale/README.md).
#   output:   artifacts/eval/paper_scale.h5, reports/paper_scale/ (headed by
#             experiments/paper_scale/conclusion.md)
.PHONY: paper-scale
paper-scale: build
	@$(MAKE) --no-print-directory all-experiments PROFILE=paper
