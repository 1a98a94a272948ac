# fsae-watchdog: placeholder until the adapters land
