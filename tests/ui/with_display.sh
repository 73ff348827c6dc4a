#!/bin/sh
# Runs the command on the current X display, or inside a private Xvfb when there is none.
if [ -n "$DISPLAY" ] || [ "$QT_QPA_PLATFORM" = "offscreen" ]; then
  exec "$@"
fi
exec xvfb-run -a -s "-screen 0 1600x1000x24" "$@"
