# One run as containers on one network: the world and the relay in one, the
# agents in two. Every service runs `antsar run --roles ...` with the same
# scenario flags, domain and run id; the agents ask the world's service by
# name (star discovery, unicast: no multicast needed). The result JSON lands
# in ./out. From the repository's top folder:
#   docker compose -f docker/compose.yaml up --build --abort-on-container-exit
x-run: &run
  image: antsar
  build:
    context: ..
    dockerfile: docker/Dockerfile
services:
  world:
    <<: *run
    command: ["run", "--roles", "world,relay", "--preset", "B8", "--agents", "20", "--walls", "penetrable",
              "--domain", "7", "--run-id", "1", "--interface", "eth0", "--discovery", "star",
              "--json", "/out/result.json"]
    volumes: ["./out:/out"]
  agents-a:
    <<: *run
    command: ["run", "--roles", "agents=0-9", "--preset", "B8", "--agents", "20", "--walls", "penetrable",
              "--domain", "7", "--run-id", "1", "--interface", "eth0", "--discovery", "star", "--peers", "world"]
    depends_on: [world]
  agents-b:
    <<: *run
    command: ["run", "--roles", "agents=10-19", "--preset", "B8", "--agents", "20", "--walls", "penetrable",
              "--domain", "7", "--run-id", "1", "--interface", "eth0", "--discovery", "star", "--peers", "world"]
    depends_on: [world]
