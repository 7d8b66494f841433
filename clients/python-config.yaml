# openapi-python-client settings (clients/generate.sh)
project_name_override: gear-rattle-client
package_name_override: gear_rattle_client
post_hooks: []
# the plot routes answer image/png or image/svg+xml: both are bytes to the client (a File)
content_type_overrides:
  image/png: application/octet-stream
  image/svg+xml: application/octet-stream
