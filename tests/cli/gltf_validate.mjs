// Runs the Khronos glTF validator (npm package gltf-validator) over .gltf/.glb files and
// prints one line per file: errors, warnings, infos, and each error's code and pointer.
// usage: node gltf_validate.mjs VALIDATOR_DIR FILE...   (exit 1 when any file has errors)
// VALIDATOR_DIR is where `npm install gltf-validator` put node_modules.
import { createRequire } from 'module';
import fs from 'fs';
import path from 'path';

const [validatorDir, ...files] = process.argv.slice(2);
const require = createRequire(path.resolve(validatorDir, 'package.json'));
const validator = require('gltf-validator');

let failed = 0;
for (const file of files) {
  const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(file)), {
    uri: path.basename(file),
    maxIssues: 50,
    externalResourceFunction: (uri) =>
      new Promise((resolve, reject) => {
        fs.readFile(path.resolve(path.dirname(file), decodeURIComponent(uri)), (err, data) =>
          err ? reject(err.toString()) : resolve(new Uint8Array(data)));
      }),
  });
  const { numErrors, numWarnings, numInfos, messages } = report.issues;
  const errors = messages.filter((m) => m.severity === 0).map((m) => `${m.code} at ${m.pointer}`);
  console.log(`${file}: ${numErrors} errors, ${numWarnings} warnings, ${numInfos} infos` +
              (errors.length ? `: ${errors.join('; ')}` : ''));
  for (const m of messages.filter((m) => m.severity === 1)) {
    console.log(`  warning ${m.code} at ${m.pointer}: ${m.message}`);
  }
  if (numErrors > 0) failed += 1;
}
process.exit(failed > 0 ? 1 : 0);
