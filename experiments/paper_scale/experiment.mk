# Experiment "paper_scale": the paper-profile experts, generalist and MTAC controller, their sweep
# (configs/sweeps/paper_scale.yaml, 30 trials per row cell, the banded test map) and one report
# (experiments/paper_scale/README.md).
#   output:   artifacts/eval/paper_scale.h5, reports/paper_scale/ (headed by
#             experiments/paper_scale/conclusion.md)
# Then the same policies on the MTAC authors' test rows (configs/sweeps/paper_scale_release.yaml,
# docs/evaluation.md "Protocols"): artifacts/eval/paper_scale_release.h5,
# reports/paper_scale_release/, and both protocols side by side in
# experiments/paper_scale/protocols.md.
.PHONY: paper-scale paper-scale-release
paper-scale: build
	@$(MAKE) --no-print-directory all-experiments PROFILE=paper
	@$(MAKE) --no-print-directory paper-scale-release

paper-scale-release: build
	$(MTAC) terrain --config configs/terrain/eval_rows_release.yaml \
	  --out artifacts/terrain/eval_rows_release.h5 --picture reports/terrain/eval_rows_release.png \
	  $(STAGE_FLAGS)
	$(MTAC) evaluate --config configs/sweeps/paper_scale_release.yaml --profile paper \
	  --out artifacts/eval/paper_scale_release.h5 --threads $(JOBS) $(STAGE_FLAGS)
	$(MTAC) report --in artifacts/eval/paper_scale_release.h5 --out reports/paper_scale_release \
	  $(STAGE_FLAGS)
	python3 experiments/paper_scale/protocols.py
