#!/usr/bin/env node
// Runs the Khronos glTF validator (npm package gltf-validator, pinned in package.json next to
// this script, installed with `npm ci` in tests/io) on one .glb/.gltf file and prints a
// summary and every reported issue.
//
//   node run_gltf_validator.js FILE
//
// Exit status: 0 when the report has no errors (warnings, infos and hints are printed but
// allowed), 1 when it has errors, 2 on a usage or read failure, 77 when the validator
// module is not installed (ctest SKIP_RETURN_CODE: a missing tool is a skip, not a pass).
// External resources are never loaded: our exports are self-contained GLBs, and a
// reference to an outside file is itself worth reporting.
'use strict';

const fs = require('fs');
const path = require('path');

function loadValidator() {
  // Resolved from this script's folder: tests/io/node_modules first.
  for (const candidate of [path.join(__dirname, 'node_modules', 'gltf-validator'), 'gltf-validator']) {
    try {
      return require(candidate);
    } catch (e) {
      if (e.code !== 'MODULE_NOT_FOUND') throw e;
    }
  }
  return null;
}

async function main() {
  if (process.argv.length !== 3) {
    console.error('usage: node run_gltf_validator.js FILE');
    return 2;
  }
  const file = process.argv[2];
  const validator = loadValidator();
  if (validator === null) {
    console.log('gltf-validator is not installed (run `npm ci` in tests/io): skipped');
    return 77;
  }
  let bytes;
  try {
    bytes = new Uint8Array(fs.readFileSync(file));
  } catch (e) {
    console.error(`cannot read ${file}: ${e.message}`);
    return 2;
  }
  const report = await validator.validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 0,  // unlimited: every issue is printed
  });
  const issues = report.issues;
  const severities = ['error', 'warning', 'info', 'hint'];
  console.log(`${report.validatorVersion ? 'gltf-validator ' + report.validatorVersion : 'gltf-validator'}: ${file}`);
  if (report.info) {
    const i = report.info;
    console.log(`  glTF ${i.version}, generator: ${i.generator || '-'}; materials ${i.materialCount}, ` +
                `draw calls ${i.drawCallCount}, vertices ${i.totalVertexCount}, triangles ${i.totalTriangleCount}`);
  }
  console.log(`  errors ${issues.numErrors}, warnings ${issues.numWarnings}, infos ${issues.numInfos}, hints ${issues.numHints}`);
  for (const m of issues.messages) {
    console.log(`  [${severities[m.severity] || m.severity}] ${m.code} at ${m.pointer || m.offset || '-'}: ${m.message}`);
  }
  return issues.numErrors === 0 ? 0 : 1;
}

main().then((code) => process.exit(code), (e) => {
  console.error(`validator failed: ${e && e.stack ? e.stack : e}`);
  process.exit(2);
});
