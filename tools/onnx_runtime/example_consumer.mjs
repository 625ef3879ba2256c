// A minimal consumer of a policy exported by `mtac export` (docs/deployment.md): reads the
// contract NAME.yaml, builds the observation from the robot's state, runs NAME.onnx and turns the
// action into joint targets and PD torques. As a program (used by mtac's tests):
//   node example_consumer.mjs NAME.onnx STATES.json   -> one {action, target, tau} per state
import { readFileSync } from 'node:fs';
import * as ort from 'onnxruntime-node';

const clip = (x, lim) => Math.min(Math.max(x, -lim), lim);

export function readContract(yamlPath) {  // the sidecar's flat "key: value" / "key: [a, b]" lines
  const c = {};
  for (const [, key, text] of readFileSync(yamlPath, 'utf8').matchAll(/^(\w+): (.*)$/gm)) {
    const list = text.startsWith('[');
    const items = list ? text.slice(1, -1).split(', ') : [text];
    const values = items.every((s) => s !== '' && isFinite(s)) ? items.map(Number) : items;
    c[key] = list ? values : values[0];
  }
  return c;
}

// s: v_B [m/s] and w_B [rad/s] (base twist in the base frame), g_B (unit gravity vector in the
// base frame), command [v_x m/s, v_y m/s, yaw rate rad/s], q [rad], qd [rad/s] (joint_names
// order), last_action (the previous action, clipped).
export function observation(c, s) {
  const q_rel = s.q.map((q, j) => q - c.default_joint_pos_rad[j]);
  const raw = [...s.v_B, ...s.w_B, ...s.g_B, ...s.command, ...q_rel, ...s.qd, ...s.last_action];
  return Float32Array.from(raw, (x, i) => clip(x * c.observation_scale[i], c.observation_clip));
}

export async function act(session, c, s) {  // once per control_period_s
  const obs = observation(c, s);
  const out = await session.run({ [c.input_name]: new ort.Tensor('float32', obs, [1, obs.length]) });
  const action = Array.from(out[c.output_name].data, (a) => clip(a, c.action_clip));
  const target = action.map((a, j) => c.default_joint_pos_rad[j] + c.action_scale * a);
  // The PD law, applied at every physics step (physics_dt_s) with the latest q and qd (and no
  // torque that would push a joint past joint_speed_limit_rad_per_s):
  const tau = target.map((t, j) => clip(c.joint_stiffness_Nm_per_rad[j] * (t - s.q[j]) -
                                        c.joint_damping_Nms_per_rad[j] * s.qd[j], c.torque_limit_Nm));
  return { action, target, tau };
}

if (process.argv[1].endsWith('example_consumer.mjs')) {
  const [model, statesPath] = process.argv.slice(2);
  const c = readContract(model.replace(/\.onnx$/, '.yaml'));
  const session = await ort.InferenceSession.create(model);
  const results = [];
  for (const s of JSON.parse(readFileSync(statesPath, 'utf8'))) results.push(await act(session, c, s));
  console.log(JSON.stringify(results));
}
