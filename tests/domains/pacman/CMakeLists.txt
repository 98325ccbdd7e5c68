# Ms. Pac-Man: the engine and the feature sets
add_subdirectory(engine)
add_subdirectory(features)
