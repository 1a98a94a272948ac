# tests for ipc
