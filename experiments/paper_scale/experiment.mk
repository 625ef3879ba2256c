# Experiment "paper_scale": the quick and paper-profile bumpy, stairs and steps experts and
# generalists on their evaluation rows (experiments/paper_scale/README.md).
#   configs:  configs/experts/{bumpy,stairs,steps,generalist}.yaml,
#             experiments/paper_scale/{bumpy,stairs,steps}_sweep.yaml
#   output:   artifacts/eval/paper_scale_{bumpy,stairs,steps}.h5,
#             reports/paper_scale_{bumpy,stairs,steps}/
.PHONY: paper-scale
paper-scale: build
	@$(MAKE) --no-print-directory expert-bumpy expert-stairs expert-steps expert-generalist PROFILE=quick
	@$(MAKE) --no-print-directory expert-bumpy expert-stairs expert-steps expert-generalist PROFILE=paper
	@for t in bumpy stairs steps; do \
	  $(MTAC) evaluate --config experiments/paper_scale/$${t}_sweep.yaml \
	    --out artifacts/eval/paper_scale_$$t.h5 --threads $(JOBS) $(STAGE_FLAGS) || exit 1; \
	  $(MTAC) report --in artifacts/eval/paper_scale_$$t.h5 --out reports/paper_scale_$$t \
	    $(STAGE_FLAGS) || exit 1; \
	done
