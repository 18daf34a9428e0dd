# smps-service: built by the service issue
