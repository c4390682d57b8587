# Yamcs server configuration of the HERA IPU ground segment (docs/ground.md).
services:
  - class: org.yamcs.http.HttpServer
    args:
      address: 127.0.0.1
      port: ${env.YAMCS_HTTP_PORT}

instances:
  - ipu

# Archive and parameter archive; ground/yamcs/start.sh points this at a writable folder.
dataDir: ${env.YAMCS_DATA_DIR}

secretKey: "hera-ipu-ground-not-secret"

yamcs-web:
  tag: "HERA IPU"
