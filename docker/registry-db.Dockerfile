# PostgreSQL 15 from Debian bookworm for the compose "fleet" profile: the
# registry shared by several gyrocomp-server replicas (docs/SCALE_OUT.md).
# Its build context is docker/ (compose does that):
#   podman build --format docker -f docker/registry-db.Dockerfile docker
FROM debian:bookworm
# No cluster at install time: the entrypoint makes one in the volume.
RUN mkdir -p /etc/postgresql-common \
 && echo 'create_main_cluster = false' > /etc/postgresql-common/createcluster.conf \
 && apt-get update \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
      postgresql-15 \
 && rm -rf /var/lib/apt/lists/*
ENV PATH=/usr/lib/postgresql/15/bin:$PATH PGDATA=/var/lib/postgresql/data
# Owned by postgres so a new named volume mounted here is too.
RUN install -d -o postgres -g postgres -m 0700 /var/lib/postgresql/data
# The cluster is made on first start into the volume; the gyrocomp role and
# database are created with the password from the secret file.
COPY --chmod=0755 registry-db-entrypoint /usr/local/bin/registry-db-entrypoint
USER postgres
EXPOSE 5432
HEALTHCHECK --interval=2s --retries=30 CMD ["pg_isready", "-h", "127.0.0.1", "-U", "gyrocomp", "-d", "gyrocomp"]
ENTRYPOINT ["registry-db-entrypoint"]
# docker/test prunes the images a newer build replaced by this label.
LABEL org.gyrocomp.image=registry-db
