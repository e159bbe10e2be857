# antsar in a container: built with the project's own setup script (the
# same steps CI runs: scripts/setup installs the Debian packages and builds
# build/), then a small runtime stage with the binaries and the libraries
# they load (Cyclone DDS and its security plugins, spdlog, fmt, toml++,
# OpenSSL). Build from the repository's top folder:
#   docker build -f docker/Dockerfile -t antsar .
FROM debian:bookworm AS build
WORKDIR /src
COPY . .
RUN scripts/setup

FROM debian:bookworm-slim AS runtime
RUN apt-get update \
 && apt-get install -y --no-install-recommends libddsc0debian libspdlog1.10 libfmt9 libtomlplusplus3 libgomp1 \
      libssl3 iproute2 \
 && rm -rf /var/lib/apt/lists/*
COPY --from=build /src/build/bin/antsar /src/build/bin/antsar-world /src/build/bin/antsar-agent \
     /src/build/bin/antsar-relay /usr/local/bin/
WORKDIR /run/antsar
ENTRYPOINT ["antsar"]
CMD ["--help"]
