//! The IPU's PUS-C profile (ECSS-E-ST-70-41C): the ICD in code. Pure: no sockets, no tokio.
