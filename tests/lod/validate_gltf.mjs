// Runs Khronos' glTF validator (npm gltf-validator, pinned in web/package.json) on each file given
// and prints one JSON line per file: {file, errors, warnings, infos, messages}. Exit status: 0 when
// every file has 0 errors and 0 warnings, 1 when some file has any, 2 when the validator is missing.
//
//   node tests/lod/validate_gltf.mjs <web/node_modules> a.glb [b.glb …]
import { createRequire } from 'node:module';
import { readFile } from 'node:fs/promises';
import path from 'node:path';

const [modules, ...files] = process.argv.slice(2);
if (!modules || files.length === 0) {
  console.error('usage: node validate_gltf.mjs <node_modules dir> file.glb [...]');
  process.exit(2);
}

let validator;
try {
  validator = createRequire(import.meta.url)(path.join(path.resolve(modules), 'gltf-validator'));
} catch (e) {
  console.error(`gltf-validator is not installed in ${modules} (run scripts/setup, or: cd web && npm ci): ${e.message}`);
  process.exit(2);
}

let bad = false;
for (const file of files) {
  const bytes = new Uint8Array(await readFile(file));
  const report = await validator.validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 1000,
    // A GLB written by boundlod references nothing outside itself.
    externalResourceFunction: (uri) => Promise.reject(new Error(`unexpected external resource ${uri}`)),
  });
  const { numErrors, numWarnings, numInfos, messages } = report.issues;
  const summary = messages.map((m) => ({ code: m.code, severity: m.severity, pointer: m.pointer, message: m.message }));
  console.log(JSON.stringify({ file, errors: numErrors, warnings: numWarnings, infos: numInfos, messages: summary }));
  if (numErrors > 0 || numWarnings > 0) bad = true;
}
process.exit(bad ? 1 : 0);
