# The EKF-DQN stack on Debian bookworm, installed by the same script CI runs.
#   docker build -f docker/Dockerfile -t ekf-dqn .
#   docker run --rm -v "$PWD/runs:/ekf-dqn/runs" ekf-dqn            # make run
FROM debian:bookworm

ENV DEBIAN_FRONTEND=noninteractive \
    PATH=/usr/bin:/usr/sbin:/bin:/sbin:/usr/local/bin

WORKDIR /ekf-dqn
# Dependencies first, so the layer survives source edits.
COPY scripts/install_deps.sh scripts/install_deps.sh
RUN scripts/install_deps.sh && rm -rf /var/lib/apt/lists/*

COPY . .
RUN make build

VOLUME ["/ekf-dqn/runs"]
CMD ["make", "run"]
