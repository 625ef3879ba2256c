# Experiment "trimesh_contact": quick policies of the trimesh surface against those of the bilinear
# surface, on the paper's rows and on the stairs rows at 0.05 m cells
# (experiments/trimesh_contact/README.md).
#   configs:  experiments/trimesh_contact/{sweep,sweep_fine,sweep_old_on_trimesh,
#             sweep_new_on_bilinear,eval_rows_fine}.yaml
#   inputs:   artifacts/policies/{bumpy,stairs,steps,generalist}{,_bilinear}.h5
#   output:   artifacts/eval/trimesh_contact{,_fine,_old_on_trimesh,_new_on_bilinear}.h5,
#             reports/trimesh_contact{,_fine,_old_on_trimesh,_new_on_bilinear}/
.PHONY: trimesh-contact
trimesh-contact: build
	@$(MAKE) --no-print-directory terrain expert-bumpy expert-stairs expert-steps expert-generalist
	$(MTAC) terrain --config experiments/trimesh_contact/eval_rows_fine.yaml \
	  --out artifacts/terrain/eval_rows_fine.h5 $(STAGE_FLAGS)
	@for s in sweep sweep_fine sweep_old_on_trimesh sweep_new_on_bilinear; do \
	  out=trimesh_contact$${s#sweep}; \
	  $(MTAC) evaluate --config experiments/trimesh_contact/$$s.yaml \
	    --out artifacts/eval/$$out.h5 --threads $(JOBS) $(STAGE_FLAGS) || exit 1; \
	  $(MTAC) report --in artifacts/eval/$$out.h5 --out reports/$$out $(STAGE_FLAGS) || exit 1; \
	done
