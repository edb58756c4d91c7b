#!/usr/bin/env bash
# Rebuilds ../assets/view.js (the bundle `swath view` embeds) from src/ with three.js and
# esbuild from npm, at the versions package-lock.json pins. Needs Node 20 and npm; cargo build
# does not (the bundle is committed).
set -euo pipefail
cd "$(dirname "$0")"
npm ci --no-audit --no-fund
npx esbuild src/main.js --bundle --minify --format=iife --target=es2020 --legal-comments=eof --outfile=../assets/view.js
ls -l ../assets/view.js
