# msg/: every record that crosses a thread or a process (commands, vehicle state, heartbeats,
# watchdog status, maps, segment layouts). Header-only. Two targets, so the pure libraries can
# take the records without the IPC cells: fsae_msg (the records: no dependency at all) and
# fsae_msg_segments (the *_segment.hpp layouts, on ipc's header-only Seqlock and SpscRing).
fsae_library(fsae_msg)
fsae_library(fsae_msg_segments DEPS fsae::fsae_msg fsae::fsae_ipc)
