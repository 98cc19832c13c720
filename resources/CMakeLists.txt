# Files built into the application as Qt resources: the consent forms (under :/consent).
add_library(acrl_resources STATIC resources.cc)
target_link_libraries(acrl_resources PUBLIC acrl_options Qt6::Core)
qt_add_resources(acrl_resources "consent_forms" PREFIX "/consent" BASE consent
  FILES consent/consent_form_en.md consent/consent_form_fr.md consent/consent_form_de.md)
