// Validate one glTF / GLB file with the Khronos glTF validator and print its report as JSON.
//
//   node tests/gltf_validate.mjs FILE
//
// The validator is the npm package gltf-validator, installed by .ci/run into .ci/node/
// (or found by node's usual module resolution). Exit status 0 with the report on stdout;
// 2 when the file cannot be read or the validator cannot parse its arguments.
import { readFileSync } from "node:fs";
import { createRequire } from "node:module";
import { basename, dirname, join } from "node:path";
import { fileURLToPath } from "node:url";

const here = dirname(fileURLToPath(import.meta.url));
const require = createRequire(join(here, "..", ".ci", "node", "package.json"));
const validator = require("gltf-validator");

const file = process.argv[2];
if (!file) {
  console.error("usage: node tests/gltf_validate.mjs FILE");
  process.exit(2);
}
try {
  const report = await validator.validateBytes(new Uint8Array(readFileSync(file)),
                                               { uri: basename(file), maxIssues: 100 });
  console.log(JSON.stringify(report));
} catch (err) {
  console.error(String(err));
  process.exit(2);
}
