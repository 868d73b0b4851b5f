# The negotiation hub (Linux, Pi-class boards).
