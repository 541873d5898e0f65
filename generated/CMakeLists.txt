# Generated systems compiled into the runtime (see generated/<system>/).
