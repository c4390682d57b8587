# The tools image that tools/jobs/campaign-k8s.yaml runs (hera-ipu-tools:latest): the `ipu` CLI
# and the `ipu-service` IPU, built from this workspace.
#
#   docker build -t hera-ipu-tools:latest .
#   docker run --rm hera-ipu-tools:latest ipu campaign --help

FROM rust:1.88-slim-bookworm AS builder
WORKDIR /src
COPY . .
RUN cargo build --release --locked --bin ipu --bin ipu-service

FROM debian:bookworm-slim
COPY --from=builder /src/target/release/ipu /src/target/release/ipu-service /usr/local/bin/
# The job mounts its output volume at /runs; nothing here needs root.
RUN useradd --create-home --uid 10001 ipu && mkdir /runs && chown ipu /runs
USER ipu
WORKDIR /runs
CMD ["ipu", "--help"]
