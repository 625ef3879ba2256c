# Experiment "paper_scale": the quick and paper-profile stairs experts and generalists on the
# stairs evaluation rows (experiments/paper_scale/README.md).
#   configs:  configs/experts/{stairs,generalist}.yaml, experiments/paper_scale/stairs_sweep.yaml
#   output:   artifacts/eval/paper_scale_stairs.h5, reports/paper_scale_stairs/
.PHONY: paper-scale
paper-scale: build
	@$(MAKE) --no-print-directory expert-stairs expert-generalist PROFILE=quick
	@$(MAKE) --no-print-directory expert-stairs expert-generalist PROFILE=paper
	$(MTAC) evaluate --config experiments/paper_scale/stairs_sweep.yaml \
	  --out artifacts/eval/paper_scale_stairs.h5 --threads $(JOBS) $(STAGE_FLAGS)
	$(MTAC) report --in artifacts/eval/paper_scale_stairs.h5 --out reports/paper_scale_stairs \
	  $(STAGE_FLAGS)
