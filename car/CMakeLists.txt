# car/: the composition layer. adapt/ (pure adapters between the parts' types), cycle/ (the one
# control cycle every runner steps) and app/ (fsae-control, the process shell around it).
add_subdirectory(adapt)
add_subdirectory(cycle)
add_subdirectory(run)
add_subdirectory(client)
add_subdirectory(app)
add_subdirectory(replay)
add_subdirectory(mcap)
