format: mllm-search.scenario/1
id: office-none-03
title: A courier with server parts waits at the back entrance
environment: office
schedule_type: none
start_time: "14:10"
time_limit_min: 45
robot_start: {region: reception_area}
query: >-
  A SwiftPost courier has arrived with the replacement server parts for IT. Find the courier, a
  man in a yellow hi-vis vest with a cap and a parcel scanner, and tell him which room to take
  the boxes to.
target:
  name: SwiftPost courier
  appearance: {role: courier, clothing: yellow hi-vis vest, accessories: [cap, parcel scanner]}
  itinerary:
    - {region: back_lobby, from: "14:02", to: "15:00", activity: waiting for IT to sign, near: reception desk}
    - {region: open_cubicles, from: "15:04", to: "15:20", activity: carrying the boxes to IT, near: desk}
database:
  - "Delivery notice: SwiftPost, expected 14:00-14:30, four boxes of server parts for IT (Open Cubicles); deliveries use the back entrance."
  - "Back entrance desk 14:05: SwiftPost courier arrived with four boxes, waiting for someone from IT to sign."
  - "Front desk 13:55: a food delivery rider is waiting for an order for the sales team."
  - "IT: Sam Okoye is on a customer site until 16:00."
distractors:
  - name: food delivery rider
    appearance: {role: courier, clothing: yellow hi-vis vest, accessories: [delivery backpack]}
    itinerary:
      - {region: reception_area, from: "13:55", to: "14:25", activity: waiting for the customer, near: reception desk}
  - name: Ben Ortiz
    appearance: {role: security guard, clothing: black uniform, accessories: [radio]}
    itinerary:
      - {region: back_lobby, from: "13:00", to: "18:00", activity: back entrance desk, near: reception desk}
  - name: Jana Horak
    appearance: {role: IT technician, clothing: black polo shirt, accessories: [lanyard]}
    itinerary:
      - {region: open_cubicles, from: "13:00", to: "17:00", activity: IT desk, near: computer}
rationale: >-
  A courier has no schedule, but deliveries use the back entrance and the back desk logged the
  SwiftPost courier waiting there at 14:05, so the Back Lobby is the most likely place; the
  Open Cubicles (IT) and the Reception Area are the other candidates. The robot starts in the
  Reception Area next to a food delivery rider in the same yellow vest, without cap or scanner.
