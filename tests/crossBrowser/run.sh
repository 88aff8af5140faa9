#!/bin/sh
# npm run test:browsers [vitest arguments]: the cross-browser spec, under a virtual X server (xvfb-run) when there is one.
# PUPPETEER_SKIP_DOWNLOAD: puppeteer-core downloads nothing anyway; this keeps any puppeteer from trying.
export PUPPETEER_SKIP_DOWNLOAD=1
if command -v xvfb-run >/dev/null; then
  exec xvfb-run -a -s "-screen 0 1280x1024x24" vitest run --config tests/crossBrowser/vitest.config.ts "$@"
fi
echo "cross-browser spec: no xvfb-run, so no X display here: the windowed browsers will skip"
exec vitest run --config tests/crossBrowser/vitest.config.ts "$@"
