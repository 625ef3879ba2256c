#!/usr/bin/python3
"""Exports legged_gym's ANYmal C actuator network (a TorchScript archive) into mtac's text format.

usage: /usr/bin/python3 scripts/export_actuator_network.py PT_FILE OUT_YAML REFERENCE_CSV [--source TEXT]

PT_FILE is legged_gym's resources/actuator_nets/anydrive_v3_lstm.pt (BSD-3-Clause, ETH Zurich and
NVIDIA). OUT_YAML gets its weights (float32 values written exactly, 9 significant digits) with the
archive's SHA-256 and the source line; REFERENCE_CSV gets recorded input sequences and the
TorchScript module's own outputs on them, which tests/sim/actuator_network_test.cc replays. Needs
PyTorch (`scripts/install_deps.sh --actuator-export`); run once by a maintainer, the outputs are
committed. docs/simulation.md, "Actuator", describes the network.
"""
import argparse
import hashlib
import math

import torch


def fmt(x):
    return "%.9g" % float(x)


def write_matrix(out, name, t):
    t = t.detach().to(torch.float32)
    if t.dim() == 1:
        out.write("%s: [%s]\n" % (name, ", ".join(fmt(v) for v in t.tolist())))
        return
    out.write("%s:  # %d x %d, row-major\n" % (name, t.shape[0], t.shape[1]))
    for row in t.tolist():
        out.write("  - [%s]\n" % ", ".join(fmt(v) for v in row))


def sequences(steps):
    """Named input sequences (position error rad, joint velocity rad/s), one joint each."""
    g = torch.Generator().manual_seed(20261224)
    seqs = {}
    t = torch.arange(steps, dtype=torch.float64) * 0.005
    seqs["sine_2hz"] = torch.stack([0.3 * torch.sin(2 * math.pi * 2 * t),
                                    0.3 * 2 * math.pi * 2 * torch.cos(2 * math.pi * 2 * t)], 1)
    step = torch.zeros(steps, 2, dtype=torch.float64)
    step[steps // 4:, 0] = 0.2
    step[steps // 2:, 0] = -0.5
    seqs["steps"] = step
    seqs["random"] = torch.cat([0.6 * (torch.rand(steps, 1, generator=g, dtype=torch.float64) - 0.5),
                                8.0 * torch.randn(steps, 1, generator=g, dtype=torch.float64)], 1)
    seqs["large"] = torch.stack([1.5 * torch.sin(2 * math.pi * 5 * t),
                                 25.0 * torch.cos(2 * math.pi * 3 * t)], 1)
    return seqs


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("pt_file")
    p.add_argument("out_yaml")
    p.add_argument("reference_csv")
    p.add_argument("--source", default="legged_gym resources/actuator_nets/anydrive_v3_lstm.pt")
    a = p.parse_args()
    sha = hashlib.sha256(open(a.pt_file, "rb").read()).hexdigest()
    net = torch.jit.load(a.pt_file, map_location="cpu").eval()
    sd = {k: v for k, v in net.state_dict().items()}
    expected = {"in_scale": (1, 1, 2), "out_scale": (1,), "linear.weight": (1, 8), "linear.bias": (1,)}
    for layer in (0, 1):
        inputs = 2 if layer == 0 else 8
        expected.update({"lstm.weight_ih_l%d" % layer: (32, inputs),
                         "lstm.weight_hh_l%d" % layer: (32, 8),
                         "lstm.bias_ih_l%d" % layer: (32,), "lstm.bias_hh_l%d" % layer: (32,)})
    for k, shape in expected.items():
        if k not in sd or tuple(sd[k].shape) != shape:
            raise SystemExit("%s: expected %s of shape %s, got %s" % (
                a.pt_file, k, shape, None if k not in sd else tuple(sd[k].shape)))
    if set(sd) != set(expected):
        raise SystemExit("%s: unexpected tensors %s" % (a.pt_file, sorted(set(sd) - set(expected))))
    with open(a.out_yaml, "w") as out:
        out.write("# legged_gym's ANYmal C series-elastic actuator network (SEA LSTM), exported by\n"
                  "# scripts/export_actuator_network.py; docs/simulation.md, \"Actuator\".\n"
                  "# Source: %s\n# (github.com/leggedrobotics/legged_gym, BSD-3-Clause: Copyright (c) 2021,\n"
                  "# ETH Zurich, Nikita Rudin; Copyright (c) 2021, NVIDIA CORPORATION & AFFILIATES).\n"
                  "# Per joint and physics step: x = in_scale * (position error rad, joint velocity\n"
                  "# rad/s); a 2-layer LSTM (PyTorch's gate order i, f, g, o); torque_Nm =\n"
                  "# out_scale * (linear_weight h_2 + linear_bias).\n" % a.source)
        out.write("source_sha256: \"%s\"\n" % sha)
        out.write("hidden_size: 8\nnum_layers: 2\n")
        write_matrix(out, "in_scale", sd["in_scale"].reshape(-1))
        out.write("out_scale: %s\n" % fmt(sd["out_scale"].reshape(-1)[0]))
        for layer in (0, 1):
            for kind in ("weight_ih", "weight_hh", "bias_ih", "bias_hh"):
                write_matrix(out, "%s_l%d" % (kind, layer), sd["lstm.%s_l%d" % (kind, layer)])
        write_matrix(out, "linear_weight", sd["linear.weight"])
        write_matrix(out, "linear_bias", sd["linear.bias"])
    # Reference: the module itself, in float32 as legged_gym runs it, one joint per sequence,
    # the state carried from step to step and zeroed at the start.
    with open(a.reference_csv, "w") as out:
        out.write("# TorchScript outputs of %s (sha256 %s), torch %s\n" % (a.source, sha,
                                                                            torch.__version__))
        out.write("sequence,step,position_error_rad,joint_vel_rad_per_s,torque_Nm\n")
        with torch.inference_mode():
            for name, seq in sequences(400).items():
                x32 = seq.to(torch.float32)
                h = torch.zeros(2, 1, 8)
                c = torch.zeros(2, 1, 8)
                for k in range(x32.shape[0]):
                    tau, (h, c) = net(x32[k].reshape(1, 1, 2), (h, c))
                    out.write("%s,%d,%s,%s,%s\n" % (name, k, fmt(x32[k, 0]), fmt(x32[k, 1]),
                                                    fmt(tau.reshape(-1)[0])))


if __name__ == "__main__":
    main()
