# The EKF-DQN stack on Debian bookworm, installed by the same script CI runs.
#   docker build -f docker/Dockerfile -t ekf-dqn .
#   docker run --rm -v "$PWD/runs:/ekf-dqn/runs" ekf-dqn            # make run
FROM debian:bookworm

ENV DEBIAN_FRONTEND=noninteractive \
    PATH=/usr/bin:/usr/sbin:/bin:/sbin:/usr/local/bin

WORKDIR /ekf-dqn
# Dependencies first, so the layer survives source edits (the Debian packages and the SSD
# person detector's weights, which fetch_ssd_model.sh puts under src/ekf_dqn_safety/models/).
COPY scripts/install_deps.sh scripts/fetch_ssd_model.sh scripts/
RUN scripts/install_deps.sh && rm -rf /var/lib/apt/lists/*

COPY . .
RUN make build

VOLUME ["/ekf-dqn/runs"]
CMD ["make", "run"]
