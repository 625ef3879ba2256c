# Experiment "paper_reproduction": the paper's Tables I-III and the integrated test-map result.
#   configs:  configs/terrain/*.yaml, configs/experts/{bumpy,stairs,steps,generalist}.yaml,
#             configs/high_level.yaml, configs/sweeps/paper.yaml, configs/paper_results.yaml
#   profile:  $(PROFILE) (default quick: the committed policies)
#   report:   reports/paper$(SUFFIX)/README.md
.PHONY: paper-reproduction
paper-reproduction: build
	@$(MAKE) --no-print-directory report SWEEP=paper
