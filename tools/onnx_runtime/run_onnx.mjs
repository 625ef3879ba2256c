// Runs an ONNX model on float32 rows with onnxruntime-node (CPU), for mtac's export tests:
//   node run_onnx.mjs MODEL.onnx IN.f32 OUT.f32
// IN.f32 holds rows x input_size little-endian float32 values (input_size from the model's
// first input); OUT.f32 receives rows x output_size. Prints the input and output names and shapes.
import { readFileSync, writeFileSync } from 'node:fs';
import * as ort from 'onnxruntime-node';

const [model, inPath, outPath] = process.argv.slice(2);
const session = await ort.InferenceSession.create(model, { executionProviders: ['cpu'] });
const input = session.inputMetadata[0];
const cols = input.shape[1];
const bytes = readFileSync(inPath);
const data = new Float32Array(bytes.buffer, bytes.byteOffset, bytes.byteLength / 4);
const rows = data.length / cols;
const result = await session.run({ [input.name]: new ort.Tensor('float32', data, [rows, cols]) });
const output = result[session.outputNames[0]];
writeFileSync(outPath, Buffer.from(output.data.buffer, output.data.byteOffset, output.data.byteLength));
console.log(JSON.stringify({ input: input.name, input_shape: [rows, cols],
                             output: session.outputNames[0], output_shape: output.dims }));
