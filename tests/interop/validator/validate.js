// Validates one .gltf or .glb with the Khronos glTF validator and prints the report as JSON.
// Usage: node validate.js FILE
// Exit code: 0 when the report has no errors and no warnings, 1 otherwise, 2 on usage/IO errors.
'use strict';
const fs = require('fs');
const path = require('path');
const validator = require('gltf-validator');

async function main() {
  const file = process.argv[2];
  if (!file) {
    console.error('usage: node validate.js FILE.gltf|FILE.glb');
    return 2;
  }
  const bytes = new Uint8Array(fs.readFileSync(file));
  const folder = path.dirname(file);
  const report = await validator.validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 0,
    externalResourceFunction: (uri) =>
      new Promise((resolve, reject) => {
        fs.readFile(path.join(folder, decodeURIComponent(uri)), (error, data) => {
          if (error) reject(error.toString());
          else resolve(new Uint8Array(data));
        });
      }),
  });
  console.log(JSON.stringify(report, null, 2));
  const issues = report.issues;
  return issues.numErrors === 0 && issues.numWarnings === 0 ? 0 : 1;
}

main().then((code) => process.exit(code), (error) => {
  console.error('validator failed: ' + error);
  process.exit(2);
});
