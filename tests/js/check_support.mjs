// Shared by the JS checks: the skip-or-fail rule for missing inputs, and reading the fixture's expectations.
import fs from 'node:fs';
import path from 'node:path';

// CI (CI=true) and MOCAPBLEND_REQUIRE_DATA=1 turn a skip into a failure, so a missing input can never pass there.
export function required() {
  const data = process.env.MOCAPBLEND_REQUIRE_DATA;
  return process.env.CI === 'true' || (data !== undefined && data !== '' && data !== '0');
}

// ctest's SKIP_RETURN_CODE for these tests.
export const kSkip = 77;

export function skipOrFail(reason) {
  if (required()) {
    console.error(`FAILED: ${reason} (CI=true or MOCAPBLEND_REQUIRE_DATA is set)`);
    process.exit(1);
  }
  console.log(`SKIPPED: ${reason}`);
  process.exit(kSkip);
}

// The fixture's <name>.expected.json beside the files, or a skip when the fixture did not write it (no ICT data).
export function readExpected(dir, name) {
  const file = path.join(dir, `${name}.expected.json`);
  if (!fs.existsSync(file)) skipOrFail(`${file} not written (gltf_fixture found no data for "${name}")`);
  const expected = JSON.parse(fs.readFileSync(file, 'utf8'));
  const bytes = fs.readFileSync(path.join(dir, expected.positions));
  expected.positions = new Float64Array(bytes.buffer, bytes.byteOffset, bytes.byteLength / 8);
  return expected;
}
