// Runs the Khronos glTF-Validator on the fixture's files:  node validate.mjs DIR NAME
// Fails on any error; prints every issue (warnings, infos and hints too) so that they are visible in the log.
import fs from 'node:fs';
import path from 'node:path';
import validator from 'gltf-validator';

import {readExpected} from './check_support.mjs';

const [dir, name] = process.argv.slice(2);
const expected = readExpected(dir, name);
let errors = 0;
for (const file of expected.files) {
  const full = path.join(dir, file);
  const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(full)), {
    uri: file,
    maxIssues: 0,  // all of them
    externalResourceFunction: (uri) => fs.promises.readFile(path.resolve(dir, decodeURIComponent(uri))),
  });
  const issues = report.issues;
  console.log(`${file}: glTF-Validator ${report.validatorVersion}: ${issues.numErrors} errors, ${issues.numWarnings} ` +
              `warnings, ${issues.numInfos} infos, ${issues.numHints} hints`);
  for (const m of issues.messages) console.log(`  [${['error', 'warning', 'info', 'hint'][m.severity]}] ${m.code} ` +
                                               `${m.pointer ?? ''}: ${m.message}`);
  const info = report.info;
  console.log(`  ${info.totalVertexCount} vertices, ${info.totalTriangleCount} triangles, ` +
              `${info.animationCount} animation(s)`);
  errors += issues.numErrors;
}
if (errors > 0) {
  console.error(`FAILED: ${errors} validation errors`);
  process.exit(1);
}
console.log(`OK: ${expected.files.length} files, 0 errors`);
