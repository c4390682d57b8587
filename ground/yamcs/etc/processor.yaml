# Processors of the IPU instance: realtime (TM from the link, commands out), and those Yamcs uses
# for archive replays and for building the parameter archive.
realtime:
  services:
    - class: org.yamcs.StreamTmPacketProvider
    - class: org.yamcs.StreamTcCommandReleaser
    - class: org.yamcs.tctm.StreamParameterProvider
    - class: org.yamcs.algorithms.AlgorithmManager
    - class: org.yamcs.parameter.LocalParameterManager
  config:
    # TCs up to the ICD's maximum packet length (the image parts of 13,9..13,11); Yamcs' default
    # buffer is 4096 octets.
    maxTcSize: 65542
    subscribeAll: true
    generateEvents: true
    tmProcessor:
      ignoreOutOfContainerEntries: false
    alarm:
      parameterCheck: true

Archive:
  services:
    - class: org.yamcs.tctm.ReplayService
    - class: org.yamcs.algorithms.AlgorithmManager

ParameterArchive:
  services:
    - class: org.yamcs.tctm.ReplayService
    - class: org.yamcs.algorithms.AlgorithmManager

ArchiveRetrieval:
  config:
    subscribeContainerArchivePartitions: false
  services:
    - class: org.yamcs.tctm.ReplayService
    - class: org.yamcs.algorithms.AlgorithmManager
